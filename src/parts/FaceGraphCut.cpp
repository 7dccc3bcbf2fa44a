#include "parts/FaceGraphCut.h"

#include <Eigen/Geometry>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <algorithm>
#include <queue>

namespace plush {
namespace {

Eigen::Vector3d normal(const TriMesh& mesh, int f) {
  const auto& t = mesh.triangles[f];
  return (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).normalized();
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

}  // namespace

bool isConcaveEdge(const TriMesh& mesh, const MeshTopology& topo, int e) {
  const auto& faces = topo.edgeFaces[e];
  if (faces.size() != 2) return false;
  return (triangleCentroid(mesh, faces[1]) - triangleCentroid(mesh, faces[0])).dot(normal(mesh, faces[0])) > 0;
}

double foldCosine(const TriMesh& mesh, const MeshTopology& topo, int e) {
  const auto& faces = topo.edgeFaces[e];
  if (faces.size() != 2) return 1.0;
  return std::clamp(normal(mesh, faces[0]).dot(normal(mesh, faces[1])), -1.0, 1.0);
}

std::vector<double> faceDistances(const TriMesh& mesh, const MeshTopology& topo, const std::vector<char>& in,
                                  const std::vector<int>& sources, double reach) {
  std::vector<double> d(mesh.numTriangles(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int f : sources)
    if (d[f] > 0) d[f] = 0, queue.push({0.0, f});
  while (!queue.empty()) {
    const auto [dist, f] = queue.top();
    queue.pop();
    if (dist > d[f]) continue;
    for (int e : topo.faceEdges[f])
      for (int g : topo.edgeFaces[e]) {
        if (g == f || !in[g]) continue;
        const double next = dist + (triangleCentroid(mesh, g) - triangleCentroid(mesh, f)).norm();
        if (next < d[g] && next <= reach) d[g] = next, queue.push({next, g});
      }
  }
  return d;
}

FaceCut minimumFaceCut(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& region,
                       const std::vector<char>& tie, const AngDistWeights& weights, const FaceSideCosts* sides) {
  std::vector<long> node(mesh.numTriangles(), -1);
  for (std::size_t i = 0; i < region.size(); ++i) node[region[i]] = static_cast<long>(i);
  struct Arc {
    long from, to;
    double angDist;
  };
  std::vector<Arc> arcs;
  double sum = 0;
  for (int f : region)
    for (int e : topo.faceEdges[f]) {
      const auto& faces = topo.edgeFaces[e];
      if (faces.size() != 2) continue;
      const int g = faces[0] == f ? faces[1] : faces[0];
      if (g < f || node[g] < 0) continue;  // each pair once
      const double mu = isConcaveEdge(mesh, topo, e) ? weights.concaveMu : weights.convexMu;
      const double angDist = mu * (1.0 - foldCosine(mesh, topo, e));
      arcs.push_back({node[f], node[g], angDist});
      sum += angDist;
    }
  const double mean = arcs.empty() ? 1.0 : std::max(sum / arcs.size(), 1e-12);
  FlowGraph graph(region.size() + 2);
  const long source = static_cast<long>(region.size()), sink = source + 1;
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
  constexpr double kTie = 1e9;
  for (int f : region) {
    if (tie[f] & 1) addArc(source, node[f], kTie, 0);
    if (tie[f] & 2) addArc(node[f], sink, kTie, 0);
    if (!sides) continue;
    // On the sink's side a face cuts its arc from the source, and the other
    // way round; only the difference of its two costs matters.
    const double onSource = sides->source[f], onSink = sides->sink[f], least = std::min(onSource, onSink);
    if (onSink > least) addArc(source, node[f], onSink - least, 0);
    if (onSource > least) addArc(node[f], sink, onSource - least, 0);
  }
  FaceCut out;
  out.cost = boost::boykov_kolmogorov_max_flow(graph, source, sink);
  // Black: on the source's side of the cut (Boost's convention).
  auto colour = boost::get(boost::vertex_color, graph);
  out.sourceSide.assign(mesh.numTriangles(), 0);
  for (int f : region)
    out.sourceSide[f] = boost::get(colour, node[f]) == boost::color_traits<boost::default_color_type>::black();
  return out;
}

}  // namespace plush
