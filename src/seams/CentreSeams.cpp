#include "seams/CentreSeams.h"

#include "seams/ShortestPaths.h"

#include <algorithm>
#include <cmath>

namespace plush {
namespace {
constexpr double kExactMirrorError = 0.006;  // mean mirror error (of the diagonal) of a plane as good as exact
constexpr double kRivalMirrorRatio = 1.25;   // a plane within this factor of the best's error is as good
}  // namespace

std::optional<MirrorPlane> centreSeamPlane(const TriMesh& mesh, CentreSeamMode mode, int* planesFound) {
  if (planesFound) *planesFound = 0;
  if (mode == CentreSeamMode::Off) return std::nullopt;
  const std::vector<MirrorPlane> planes = findMirrorPlanes(mesh);
  if (planes.empty()) return std::nullopt;
  // Planes as good as the best: exact ones, or within a quarter of its
  // error. Boxes, spheres, pipes and gears have two or three exact ones and
  // a plate two close ones; an animal has one, its next plane clearly worse.
  const double rival = std::max(kExactMirrorError, kRivalMirrorRatio * planes.front().meanError);
  const int good = static_cast<int>(std::count_if(planes.begin(), planes.end(),
                                                  [&](const MirrorPlane& p) { return p.meanError <= rival; }));
  if (planesFound) *planesFound = good;
  if (mode == CentreSeamMode::Bilateral && good != 1) return std::nullopt;
  return planes.front();
}

std::vector<int> centreSeamEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const MirrorPlane& plane) {
  // The plane's section: the edges it crosses (a vertex on it counts as on
  // the positive side), chained face by face into loops.
  std::vector<char> above(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v) above[v] = plane.signedDistance(mesh.positions[v]) >= 0;
  auto crossed = [&](int e) { return above[topo.edges[e][0]] != above[topo.edges[e][1]]; };
  auto crossing = [&](int e) {
    const Eigen::Vector3d& a = mesh.positions[topo.edges[e][0]];
    const Eigen::Vector3d& b = mesh.positions[topo.edges[e][1]];
    const double da = plane.signedDistance(a), db = plane.signedDistance(b);
    return Eigen::Vector3d(a + (b - a) * (da / (da - db)));
  };
  std::vector<char> visited(topo.numEdges(), 0);
  std::vector<int> longest;
  double longestLength = 0;
  for (int start = 0; start < topo.numEdges(); ++start) {
    if (visited[start] || !crossed(start) || topo.edgeFaces[start].size() != 2) continue;
    std::vector<int> loop;
    int e = start, face = topo.edgeFaces[start][0];
    bool closed = false;
    while (!visited[e]) {
      visited[e] = 1;
      loop.push_back(e);
      int next = -1;
      for (int g : topo.faceEdges[face])
        if (g != e && crossed(g)) next = g;
      if (next < 0 || topo.edgeFaces[next].size() != 2) break;
      face = topo.edgeFaces[next][0] == face ? topo.edgeFaces[next][1] : topo.edgeFaces[next][0];
      e = next;
      closed = e == start;
    }
    if (!closed) continue;
    double length = 0;
    for (std::size_t k = 0; k < loop.size(); ++k)
      length += (crossing(loop[k]) - crossing(loop[(k + 1) % loop.size()])).norm();
    if (length > longestLength) {
      longestLength = length;
      longest = loop;
    }
  }
  if (longest.size() < 8) return {};
  // Along the longest loop, the nearer end of every few crossed edges is a
  // waypoint; W-shortest paths between them, held to the plane, make the seam.
  const double near = 2.0 * meanEdgeLength(mesh);
  std::vector<double> onPlane(w.size());
  for (int e = 0; e < topo.numEdges(); ++e) {
    const Eigen::Vector3d mid = 0.5 * (mesh.positions[topo.edges[e][0]] + mesh.positions[topo.edges[e][1]]);
    const double d = plane.signedDistance(mid) / near;
    // A floor under W, which is near zero in places: the plane must still pull.
    onPlane[e] = (w[e] + 1e-3) * (1.0 + d * d);
  }
  const int step = std::max(1, static_cast<int>(longest.size()) / 24);
  std::vector<int> waypoints;
  for (std::size_t k = 0; k < longest.size(); k += step) {
    const auto& ends = topo.edges[longest[k]];
    const int v = std::abs(plane.signedDistance(mesh.positions[ends[0]])) <=
                          std::abs(plane.signedDistance(mesh.positions[ends[1]]))
                      ? ends[0]
                      : ends[1];
    if (waypoints.empty() || waypoints.back() != v) waypoints.push_back(v);
  }
  const std::vector<char> anywhere(mesh.numVertices(), 1);
  const std::vector<std::uint8_t> none(topo.numEdges(), 0);
  std::vector<int> edges;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const int a = waypoints[k], b = waypoints[(k + 1) % waypoints.size()];
    if (a == b) continue;
    const std::vector<int> path = shortestPathBetweenSets(topo, onPlane, {a}, {b}, anywhere, none);
    edges.insert(edges.end(), path.begin(), path.end());
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace plush
