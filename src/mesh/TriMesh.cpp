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

double surfaceArea(const TriMesh& mesh) {
  double area = 0.0;
  for (int f = 0; f < mesh.numTriangles(); ++f) area += triangleArea(mesh, f);
  return area;
}

Eigen::Vector3d areaCentroid(const TriMesh& mesh) {
  double area = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double a = triangleArea(mesh, f);
    area += a;
    centroid += a * triangleCentroid(mesh, f);
  }
  return area > 0 ? Eigen::Vector3d(centroid / area) : Eigen::Vector3d::Zero();
}

double meanEdgeLength(const TriMesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).norm();
  return mesh.numTriangles() > 0 ? sum / (3.0 * mesh.numTriangles()) : 0.0;
}

std::vector<TriMesh> splitFaces(const TriMesh& mesh, const std::vector<int>& faceGroup, int groups) {
  std::vector<TriMesh> parts(groups);
  std::vector<int> index(mesh.numVertices(), -1), owner(mesh.numVertices(), -1);
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const int g = faceGroup[f];
    TriMesh& part = parts[g];
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      if (owner[v] != g) owner[v] = g, index[v] = part.numVertices(), part.positions.push_back(mesh.positions[v]);
      t[k] = index[v];
    }
    part.triangles.push_back(t);
  }
  return parts;
}

}  // namespace plush
