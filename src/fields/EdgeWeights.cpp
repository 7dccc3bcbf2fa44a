#include "fields/EdgeWeights.h"

#include "fields/AxisAverage.h"

#include <cmath>

namespace plush {
namespace {

// w_ie = (w_ia + w_ib) / 2 over the union of both vertices' bones.
int mergeEdgeBones(const VertexBoneWeights& weights, int a, int b, int* ids, double* ws) {
  int count = 0;
  for (int end : {a, b})
    for (int k = 0; k < kBonesPerVertex; ++k) {
      const int bone = weights.bone[end][k];
      if (bone < 0) continue;
      int slot = 0;
      while (slot < count && ids[slot] != bone) ++slot;
      if (slot == count) { ids[count] = bone; ws[count] = 0.0; ++count; }
      ws[slot] += 0.5 * weights.weight[end][k];
    }
  return count;
}

}  // namespace

EdgeWeightField computeEdgeWeights(const TriMesh& mesh, const MeshTopology& topo,
                                   const Eigen::VectorXd& meanCurvature,
                                   const std::vector<Eigen::Vector3d>& boneAxes,
                                   const VertexBoneWeights& weights,
                                   const EdgeWeightOptions& options) {
  const int ne = topo.numEdges();
  EdgeWeightField f;
  f.wg.resize(ne);
  f.ws.resize(ne);
  f.wc.resize(ne);
  f.w.resize(ne);
  double lmax = 0.0;
  for (int e = 0; e < ne; ++e) {
    f.wg[e] = (mesh.positions[topo.edges[e][1]] - mesh.positions[topo.edges[e][0]]).norm();
    lmax = std::max(lmax, f.wg[e]);
  }
  if (lmax > 0) f.wg /= lmax;

  for (int e = 0; e < ne; ++e) {
    const int a = topo.edges[e][0], b = topo.edges[e][1];
    int ids[2 * kBonesPerVertex];
    double ws[2 * kBonesPerVertex];
    Eigen::Vector3d dirs[2 * kBonesPerVertex];
    const int count = mergeEdgeBones(weights, a, b, ids, ws);
    for (int i = 0; i < count; ++i) dirs[i] = boneAxes[ids[i]];
    const AxisAverage avg = averageAxis(dirs, ws, count);
    const Eigen::Vector3d edge = mesh.positions[b] - mesh.positions[a];
    const double len = edge.norm();
    const double cosTheta = len > 0 ? std::abs(edge.dot(avg.axis)) / len : 0.0;
    f.ws[e] = 1.0 - std::min(1.0, avg.agreement) * cosTheta;
    f.wc[e] = 1.0 / (1.0 + std::abs(meanCurvature[a]) + std::abs(meanCurvature[b]));
    f.w[e] = std::pow(f.wg[e], options.alpha) * std::pow(f.ws[e], options.beta) *
             std::pow(f.wc[e], options.gamma);
  }

  f.vertexSeamCost = Eigen::VectorXd::Zero(mesh.numVertices());
  Eigen::VectorXd count = Eigen::VectorXd::Zero(mesh.numVertices());
  for (int e = 0; e < ne; ++e)
    for (int v : topo.edges[e]) {
      f.vertexSeamCost[v] += f.w[e];
      count[v] += 1.0;
    }
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (count[v] > 0) f.vertexSeamCost[v] /= count[v];
  return f;
}

}  // namespace plush
