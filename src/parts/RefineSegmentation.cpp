#include "parts/RefineSegmentation.h"

#include <Eigen/Geometry>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace plush {
namespace {

Eigen::Vector3d normal(const TriMesh& mesh, int f) {
  const auto& t = mesh.triangles[f];
  return (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).normalized();
}

// The face across edge `e` from `f`, or -1.
int across(const MeshTopology& topo, int e, int f) {
  const auto& faces = topo.edgeFaces[e];
  if (faces.size() != 2) return -1;
  return faces[0] == f ? faces[1] : faces[0];
}

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using FlowGraph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>>,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

// One pair: relabels the band between parts a and b in `labels`.
void refinePair(const TriMesh& mesh, const MeshTopology& topo, int a, int b, const RefineOptions& options,
                std::vector<int>& labels) {
  const int n = mesh.numTriangles();
  // The smaller part's bounding-box diagonal.
  double area[2] = {0, 0};
  Eigen::Vector3d lo[2], hi[2];
  for (int k = 0; k < 2; ++k) lo[k] = Eigen::Vector3d::Constant(1e300), hi[k] = -lo[k];
  for (int f = 0; f < n; ++f) {
    const int k = labels[f] == a ? 0 : labels[f] == b ? 1 : -1;
    if (k < 0) continue;
    area[k] += triangleArea(mesh, f);
    for (int v : mesh.triangles[f]) lo[k] = lo[k].cwiseMin(mesh.positions[v]), hi[k] = hi[k].cwiseMax(mesh.positions[v]);
  }
  const int smaller = area[0] <= area[1] ? 0 : 1;
  const double reach = options.bandFraction * (hi[smaller] - lo[smaller]).norm();
  // The band: faces of a and b within `reach` of their common boundary,
  // measured between face centroids across shared edges.
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() != 2) continue;
    const int la = labels[faces[0]], lb = labels[faces[1]];
    if (!((la == a && lb == b) || (la == b && lb == a))) continue;
    for (int f : faces)
      if (distance[f] > 0) distance[f] = 0, queue.push({0.0, f});
  }
  if (queue.empty()) return;
  while (!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if (d > distance[f]) continue;
    for (int e : topo.faceEdges[f]) {
      const int g = across(topo, e, f);
      if (g < 0 || (labels[g] != a && labels[g] != b)) continue;
      const double next = d + (triangleCentroid(mesh, g) - triangleCentroid(mesh, f)).norm();
      if (next < distance[g] && next <= reach) distance[g] = next, queue.push({next, g});
    }
  }
  std::vector<long> node(n, -1);
  std::vector<int> band;
  for (int f = 0; f < n; ++f)
    if (std::isfinite(distance[f])) node[f] = static_cast<long>(band.size()), band.push_back(f);
  // AngDist across each edge inside the band (mu: 1 concave, 0.1 convex).
  struct Arc {
    long from, to;
    double angDist;
  };
  std::vector<Arc> arcs;
  double sum = 0;
  for (int f : band)
    for (int e : topo.faceEdges[f]) {
      const int g = across(topo, e, f);
      if (g < f || g < 0 || node[g] < 0) continue;  // each pair once
      const Eigen::Vector3d nf = normal(mesh, f), ng = normal(mesh, g);
      const bool concave = (triangleCentroid(mesh, g) - triangleCentroid(mesh, f)).dot(nf) > 0;
      const double angDist = (concave ? options.concaveMu : options.convexMu) * (1.0 - std::clamp(nf.dot(ng), -1.0, 1.0));
      arcs.push_back({node[f], node[g], angDist});
      sum += angDist;
    }
  const double mean = arcs.empty() ? 1.0 : std::max(sum / arcs.size(), 1e-12);
  FlowGraph graph(band.size() + 2);
  const long source = static_cast<long>(band.size()), sink = source + 1;
  auto capacity = boost::get(boost::edge_capacity, graph);
  auto reverse = boost::get(boost::edge_reverse, graph);
  auto addArc = [&](long u, long v, double forward, double backward) {
    const auto e = boost::add_edge(u, v, graph).first, r = boost::add_edge(v, u, graph).first;
    capacity[e] = forward, capacity[r] = backward;
    reverse[e] = r, reverse[r] = e;
  };
  for (const Arc& arc : arcs) {
    const double c = 1.0 / (1.0 + arc.angDist / mean);
    addArc(arc.from, arc.to, c, c);
  }
  // The band's outer faces: tied to their part (infinite capacity).
  const double tie = 1e9;
  for (int f : band)
    for (int e : topo.faceEdges[f]) {
      const int g = across(topo, e, f);
      if (g < 0 || node[g] >= 0) continue;
      if (labels[g] == a) addArc(source, node[f], tie, 0);
      if (labels[g] == b) addArc(node[f], sink, tie, 0);
    }
  boost::boykov_kolmogorov_max_flow(graph, source, sink);
  // Black: on the source's side of the cut (Boost's convention).
  auto colour = boost::get(boost::vertex_color, graph);
  for (int f : band)
    labels[f] = boost::get(colour, node[f]) == boost::color_traits<boost::default_color_type>::black() ? a : b;
}

}  // namespace

std::vector<int> refinePartBoundaries(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                      const RefineOptions& options) {
  std::vector<int> labels = facePart;
  std::set<std::pair<int, int>> pairs;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() == 2 && labels[faces[0]] != labels[faces[1]])
      pairs.insert(std::minmax(labels[faces[0]], labels[faces[1]]));
  }
  for (const auto& [a, b] : pairs) refinePair(mesh, topo, a, b, options, labels);
  return labels;
}

namespace {

// The area where `a` agrees with `b` once each part of `a` is mapped to the
// label of `b` it overlaps most, over the total.
double oneWayAgreement(const TriMesh& mesh, const std::vector<int>& a, const std::vector<int>& b) {
  std::map<std::pair<int, int>, double> overlap;
  double total = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double area = triangleArea(mesh, f);
    overlap[{a[f], b[f]}] += area;
    total += area;
  }
  std::map<int, double> best;  // part of a -> its largest overlap
  for (const auto& [key, area] : overlap) best[key.first] = std::max(best[key.first], area);
  double agreed = 0;
  for (const auto& [part, area] : best) agreed += area;
  return total > 0 ? agreed / total : 1.0;
}

}  // namespace

double labelAgreement(const TriMesh& mesh, const std::vector<int>& predicted, const std::vector<int>& truth) {
  // Both ways, so that neither splitting a part nor merging two pays.
  return std::min(oneWayAgreement(mesh, predicted, truth), oneWayAgreement(mesh, truth, predicted));
}

}  // namespace plush
