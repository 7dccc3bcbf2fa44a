#include "seams/ShortestPaths.h"

#include "util/ParallelFor.h"

#include <cstdint>
#include <limits>
#include <queue>

namespace plush {
namespace {

struct Tree {
  std::vector<double> distance;
  std::vector<int> viaEdge;  // edge to the predecessor, -1 at a source
};

// Dijkstra from several sources at once; `allowed`/`forbidden` may be empty.
Tree dijkstra(const MeshTopology& topo, const std::vector<double>& w, const std::vector<int>& sources,
              const std::vector<char>* allowed, const std::vector<std::uint8_t>* forbidden, int stopAt = -1,
              const std::vector<char>* stopSet = nullptr, int* reached = nullptr) {
  const int n = static_cast<int>(topo.vertexNeighbours.size());
  Tree t;
  t.distance.assign(n, std::numeric_limits<double>::infinity());
  t.viaEdge.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    t.distance[s] = 0.0;
    queue.push({0.0, s});
  }
  // Settled vertices keep their predecessor: re-parenting one on a tie could
  // close a cycle of zero-weight edges (W is 0 on an edge along a bone).
  std::vector<char> settled(n, 0);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (settled[v] || d > t.distance[v]) continue;
    settled[v] = 1;
    if (v == stopAt || (stopSet && (*stopSet)[v])) {
      if (reached) *reached = v;
      break;
    }
    for (int e : topo.vertexEdges[v]) {
      if (forbidden && (*forbidden)[e]) continue;
      const int u = topo.edges[e][0] == v ? topo.edges[e][1] : topo.edges[e][0];
      if (settled[u] || (allowed && !(*allowed)[u])) continue;
      const double nd = d + w[e];
      if (nd < t.distance[u] || (nd == t.distance[u] && t.viaEdge[u] >= 0 && e < t.viaEdge[u])) {
        t.distance[u] = nd;
        t.viaEdge[u] = e;
        queue.push({nd, u});
      }
    }
  }
  return t;
}

std::vector<int> pathTo(const MeshTopology& topo, const Tree& tree, int target) {
  std::vector<int> path;
  if (!(tree.distance[target] < std::numeric_limits<double>::infinity())) return path;
  for (int v = target; tree.viaEdge[v] >= 0;) {
    const int e = tree.viaEdge[v];
    path.push_back(e);
    v = topo.edges[e][0] == v ? topo.edges[e][1] : topo.edges[e][0];
  }
  return path;
}

}  // namespace

std::vector<std::vector<int>> allPairsShortestPaths(const MeshTopology& topo, const std::vector<double>& w,
                                                    const std::vector<int>& sources, int threads) {
  const int k = static_cast<int>(sources.size());
  std::vector<std::vector<std::vector<int>>> fromSource(k);
  parallelFor(k, threads, [&](int i) {
    const Tree tree = dijkstra(topo, w, {sources[i]}, nullptr, nullptr);
    for (int j = i + 1; j < k; ++j) fromSource[i].push_back(pathTo(topo, tree, sources[j]));
  });
  std::vector<std::vector<int>> paths;
  for (auto& list : fromSource)
    for (auto& p : list) paths.push_back(std::move(p));
  return paths;
}

std::vector<int> shortestPathBetweenSets(const MeshTopology& topo, const std::vector<double>& w,
                                         const std::vector<int>& from, const std::vector<int>& to,
                                         const std::vector<char>& allowed,
                                         const std::vector<std::uint8_t>& forbidden) {
  std::vector<char> target(topo.vertexNeighbours.size(), 0);
  for (int v : to) target[v] = 1;
  int reached = -1;
  const Tree tree = dijkstra(topo, w, from, &allowed, &forbidden, -1, &target, &reached);
  if (reached < 0) return {};
  return pathTo(topo, tree, reached);
}

}  // namespace plush
