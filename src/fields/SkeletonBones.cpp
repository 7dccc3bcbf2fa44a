#include "fields/SkeletonBones.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace plush {
namespace {

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Indices into `chain` where Douglas-Peucker keeps a point (first and last included).
std::vector<int> douglasPeucker(const std::vector<Eigen::Vector3d>& points, double tolerance) {
  const int n = static_cast<int>(points.size());
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    int worst = -1;
    double worstDistance = tolerance;
    for (int k = i + 1; k < j; ++k) {
      const double d = distanceToSegment(points[k], points[i], points[j]);
      if (d > worstDistance) { worstDistance = d; worst = k; }
    }
    if (worst >= 0) {
      keep[worst] = 1;
      stack.push_back({i, worst});
      stack.push_back({worst, j});
    }
  }
  std::vector<int> kept;
  for (int k = 0; k < n; ++k)
    if (keep[k]) kept.push_back(k);
  return kept;
}

}  // namespace

BoneSet splitIntoBones(const CurveSkeleton& skeleton, double tolerance) {
  const int n = static_cast<int>(skeleton.nodes.size());
  std::vector<std::vector<std::pair<int, int>>> adjacent(n);  // (neighbour, edge)
  for (int e = 0; e < static_cast<int>(skeleton.edges.size()); ++e) {
    const auto [a, b] = std::pair(skeleton.edges[e][0], skeleton.edges[e][1]);
    adjacent[a].push_back({b, e});
    adjacent[b].push_back({a, e});
  }
  BoneSet set;
  set.nodeBone.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (adjacent[v].size() == 1) set.leaves.push_back(v);

  // Chains run between nodes whose degree is not 2; loops of degree-2 nodes
  // (a torus' skeleton) are walked from any of their nodes.
  std::vector<char> edgeUsed(skeleton.edges.size(), 0);
  std::vector<std::vector<int>> chains;
  auto walk = [&](int start, int firstEdge, int next) {
    std::vector<int> chain{start, next};
    edgeUsed[firstEdge] = 1;
    int current = next;
    while (adjacent[current].size() == 2 && current != start) {
      int step = -1;
      for (auto [w, e] : adjacent[current])
        if (!edgeUsed[e]) { step = w; edgeUsed[e] = 1; break; }
      if (step < 0) break;
      chain.push_back(step);
      current = step;
    }
    chains.push_back(std::move(chain));
  };
  for (int v = 0; v < n; ++v)
    if (adjacent[v].size() != 2)
      for (auto [w, e] : adjacent[v])
        if (!edgeUsed[e]) walk(v, e, w);
  for (int v = 0; v < n; ++v)
    for (auto [w, e] : adjacent[v])
      if (!edgeUsed[e]) walk(v, e, w);

  for (const auto& chain : chains) {
    std::vector<Eigen::Vector3d> points;
    for (int node : chain) points.push_back(skeleton.nodes[node]);
    const std::vector<int> kept = douglasPeucker(points, tolerance);
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
      Bone bone;
      for (int i = kept[k]; i <= kept[k + 1]; ++i) bone.nodes.push_back(chain[i]);
      bone.start = points[kept[k]];
      bone.end = points[kept[k + 1]];
      const Eigen::Vector3d d = bone.end - bone.start;
      bone.direction = d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
      const int id = static_cast<int>(set.bones.size());
      // Interior nodes belong to this bone; shared end nodes to the first bone that reaches them.
      for (int node : bone.nodes)
        if (set.nodeBone[node] < 0) set.nodeBone[node] = id;
      set.bones.push_back(std::move(bone));
    }
  }
  // A skeleton without edges (a sphere can collapse to a point): one bone with
  // no direction, so no direction is preferred anywhere.
  if (set.bones.empty()) {
    Bone bone;
    bone.start = bone.end = skeleton.nodes.front();
    bone.direction = Eigen::Vector3d::Zero();
    for (int v = 0; v < n; ++v) bone.nodes.push_back(v);
    set.bones.push_back(std::move(bone));
  }
  for (int& b : set.nodeBone)
    if (b < 0) b = 0;
  return set;
}

}  // namespace plush
