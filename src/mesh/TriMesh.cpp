#include "mesh/TriMesh.h"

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

}  // namespace plush
