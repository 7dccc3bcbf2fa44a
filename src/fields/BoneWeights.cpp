#include "fields/BoneWeights.h"

#include "fields/Laplacian.h"
#include "mesh/Errors.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <numeric>

namespace plush {

VertexBoneWeights computeBoneWeights(const TriMesh& mesh, const std::vector<int>& vertexBone,
                                     int numBones, double smoothingLength) {
  const int n = mesh.numVertices();
  const SparseMatrix c = cotanStiffness(mesh);
  const Eigen::VectorXd area = vertexAreas(mesh);
  SparseMatrix a = smoothingLength * smoothingLength * c;
  for (int v = 0; v < n; ++v) a.coeffRef(v, v) += area[v];
  Eigen::SimplicialLDLT<SparseMatrix> solver(a);
  if (solver.info() != Eigen::Success)
    throw SolverFailure("bone weights: the heat system could not be factorised");

  // Diffuse one bone at a time and keep a running top 4 per vertex, so memory
  // stays O(V) however many bones there are.
  VertexBoneWeights out;
  out.bone.assign(n, {-1, -1, -1, -1});
  out.weight.assign(n, {0, 0, 0, 0});
  Eigen::VectorXd rhs(n);
  for (int b = 0; b < numBones; ++b) {
    for (int v = 0; v < n; ++v) rhs[v] = vertexBone[v] == b ? area[v] : 0.0;
    if (rhs.sum() == 0.0) continue;
    const Eigen::VectorXd w = solver.solve(rhs);
    for (int v = 0; v < n; ++v) {
      double value = std::max(0.0, w[v]);
      auto& ids = out.bone[v];
      auto& ws = out.weight[v];
      if (value <= ws[kBonesPerVertex - 1]) continue;
      int k = kBonesPerVertex - 1;
      while (k > 0 && ws[k - 1] < value) {
        ws[k] = ws[k - 1];
        ids[k] = ids[k - 1];
        --k;
      }
      ws[k] = value;
      ids[k] = b;
    }
  }
  for (int v = 0; v < n; ++v) {
    auto& ws = out.weight[v];
    const double sum = std::accumulate(ws.begin(), ws.end(), 0.0);
    if (sum > 0) {
      for (double& x : ws) x /= sum;
    } else {
      // Unreachable in practice (diffusion reaches every vertex); fall back to the own bone.
      out.bone[v] = {vertexBone[v], -1, -1, -1};
      ws = {1, 0, 0, 0};
    }
  }
  return out;
}

}  // namespace plush
