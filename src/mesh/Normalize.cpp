#include "mesh/Normalize.h"

#include <Eigen/Geometry>

namespace plush {

Eigen::Vector3d surfaceCentroid(const TriMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const auto &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    sum += w * (a + b + c) / 3.0;
    area += w;
  }
  return area > 0.0 ? Eigen::Vector3d(sum / area) : Eigen::Vector3d::Zero();
}

double boundingBoxDiagonal(const TriMesh& mesh) {
  if (mesh.positions.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.positions.front(), hi = lo;
  for (const auto& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

NormalizeTransform normalizeToUnitDiagonal(TriMesh& mesh) {
  NormalizeTransform t;
  t.center = surfaceCentroid(mesh);
  const double diagonal = boundingBoxDiagonal(mesh);
  t.scale = diagonal > 0.0 ? 1.0 / diagonal : 1.0;
  for (auto& p : mesh.positions) p = (p - t.center) * t.scale;
  return t;
}

}  // namespace plush
