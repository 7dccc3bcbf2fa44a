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

}  // namespace plush
