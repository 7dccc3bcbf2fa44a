#include "mesh/TriMesh.h"

#include <Eigen/Geometry>

#include <numeric>

namespace plush {

void ensureFaceArrays(TriMesh& mesh) {
  const size_t n = mesh.triangles.size();
  if (mesh.sourceFace.empty()) {
    mesh.sourceFace.resize(n);
    std::iota(mesh.sourceFace.begin(), mesh.sourceFace.end(), 0);
  }
  if (mesh.faceLabel.empty()) mesh.faceLabel.assign(n, 0);
}

double triangleArea(const TriMesh& mesh, int f) {
  const auto& t = mesh.triangles[f];
  const auto& p = mesh.positions;
  return 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
}

Eigen::Vector3d triangleCentroid(const TriMesh& mesh, int f) {
  const auto& t = mesh.triangles[f];
  return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
}

double meanEdgeLength(const TriMesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).norm();
  return mesh.numTriangles() > 0 ? sum / (3.0 * mesh.numTriangles()) : 0.0;
}

}  // namespace plush
