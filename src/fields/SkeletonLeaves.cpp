#include "fields/SkeletonLeaves.h"

#include <cmath>
#include <vector>

namespace plush {
namespace {

struct SkeletonGraph {
  std::vector<std::vector<int>> adjacent;   // node neighbours
  std::vector<std::vector<int>> collapsed;  // mesh vertices per node

  SkeletonGraph(const CurveSkeleton& s, int numVertices) : adjacent(s.nodes.size()), collapsed(s.nodes.size()) {
    for (const auto& e : s.edges) {
      adjacent[e[0]].push_back(e[1]);
      adjacent[e[1]].push_back(e[0]);
    }
    for (int v = 0; v < numVertices; ++v) collapsed[s.vertexNode[v]].push_back(v);
  }

  // Nodes from `leaf` inward: at most `maxNodes`, ending at the first node
  // whose degree is not 2 (included).
  std::vector<int> terminalChain(int leaf, int maxNodes) const {
    std::vector<int> chain{leaf};
    int previous = leaf, current = adjacent[leaf][0];
    while (static_cast<int>(chain.size()) < maxNodes) {
      chain.push_back(current);
      if (adjacent[current].size() != 2) break;
      const int next = adjacent[current][0] == previous ? adjacent[current][1] : adjacent[current][0];
      previous = current;
      current = next;
    }
    return chain;
  }
};

double distanceToSurface(const TriMesh& mesh, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (const auto& q : mesh.positions) best = std::min(best, (q - p).squaredNorm());
  return std::sqrt(best);
}

}  // namespace

int pruneSpurs(CurveSkeleton& skeleton, const TriMesh& mesh, double minReach) {
  const int n = static_cast<int>(skeleton.nodes.size());
  const SkeletonGraph graph(skeleton, mesh.numVertices());
  std::vector<int> replacement(n);  // the node that takes over each node's vertices
  for (int i = 0; i < n; ++i) replacement[i] = i;
  std::vector<char> removed(n, 0);
  int pruned = 0;
  for (int leaf = 0; leaf < n; ++leaf) {
    if (graph.adjacent[leaf].size() != 1) continue;
    const std::vector<int> chain = graph.terminalChain(leaf, n);
    const int junction = chain.back();
    if (graph.adjacent[junction].size() < 3) continue;  // the whole skeleton is this chain
    const Eigen::Vector3d& j = skeleton.nodes[junction];
    const Eigen::Vector3d out = skeleton.nodes[leaf] - j;
    if (out.norm() > 0) {
      const Eigen::Vector3d d = out.normalized();
      double reach = out.norm();
      for (int node : chain)
        for (int v : graph.collapsed[node]) reach = std::max(reach, (mesh.positions[v] - j).dot(d));
      if (reach >= minReach * distanceToSurface(mesh, j)) continue;
    }
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      removed[chain[k]] = 1;
      replacement[chain[k]] = junction;
    }
    ++pruned;
  }
  if (pruned == 0) return 0;
  std::vector<int> newIndex(n, -1);
  CurveSkeleton kept;
  for (int i = 0; i < n; ++i)
    if (!removed[i]) {
      newIndex[i] = static_cast<int>(kept.nodes.size());
      kept.nodes.push_back(skeleton.nodes[i]);
    }
  for (const auto& e : skeleton.edges)
    if (!removed[e[0]] && !removed[e[1]]) kept.edges.push_back({newIndex[e[0]], newIndex[e[1]]});
  kept.vertexNode.resize(skeleton.vertexNode.size());
  for (std::size_t v = 0; v < skeleton.vertexNode.size(); ++v)
    kept.vertexNode[v] = newIndex[replacement[skeleton.vertexNode[v]]];
  skeleton = std::move(kept);
  return pruned;
}

int extendLeavesToSurface(CurveSkeleton& skeleton, const TriMesh& mesh, int lookBack) {
  const SkeletonGraph graph(skeleton, mesh.numVertices());
  int moved = 0;
  for (int leaf = 0; leaf < static_cast<int>(skeleton.nodes.size()); ++leaf) {
    if (graph.adjacent[leaf].size() != 1) continue;
    const std::vector<int> chain = graph.terminalChain(leaf, lookBack + 1);
    const Eigen::Vector3d inner = skeleton.nodes[chain.back()];
    double farthest = (skeleton.nodes[leaf] - inner).norm();
    int tipVertex = -1;
    for (int node : chain)
      for (int v : graph.collapsed[node]) {
        const double d = (mesh.positions[v] - inner).norm();
        if (d > farthest) { farthest = d; tipVertex = v; }
      }
    if (tipVertex >= 0) {
      skeleton.nodes[leaf] = mesh.positions[tipVertex];
      ++moved;
    }
  }
  return moved;
}

}  // namespace plush
