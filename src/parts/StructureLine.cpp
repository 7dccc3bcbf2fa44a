#include "parts/StructureLine.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace plush {
namespace {

// Subdivisions of a spline interval whose samples project onto faces that
// share neither an edge nor a vertex, before the line is given up.
constexpr int kMaxSubdivisions = 10;
// Edge crossings that cannot snap to their vertex stay this far from it.
constexpr double kMinEdgeParameter = 0.02;

std::vector<double> arcLengths(const TriMesh& mesh, const std::vector<int>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] = s[i - 1] + (mesh.positions[path[i]] - mesh.positions[path[i - 1]]).norm();
  return s;
}

// The point at arc length `at` along the chain (clamped to its ends).
Eigen::Vector3d chainPoint(const TriMesh& mesh, const std::vector<int>& path, const std::vector<double>& s, double at) {
  at = std::clamp(at, 0.0, s.back());
  const std::size_t i = std::min<std::size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin(), s.size() - 1);
  if (i == 0) return mesh.positions[path[0]];
  const double length = s[i] - s[i - 1];
  const double t = length > 0 ? (at - s[i - 1]) / length : 0.0;
  return (1 - t) * mesh.positions[path[i - 1]] + t * mesh.positions[path[i]];
}

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// The point of triangle abc closest to p (Ericson, Real-Time Collision
// Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Projected {
  int face = -1;
  Eigen::Vector3d x;
};

// The spline of one structure line and the faces its spans may land on.
class TracedSpline {
 public:
  // `s`: the chain's arc length at each of its vertices.
  TracedSpline(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path, const std::vector<double>& s,
               const std::vector<int>& controls)
      : mesh_(mesh), topo_(topo) {
    closed_ = path.front() == path.back();
    // Control points: the chain's mean position over a window around each
    // (half the gap to the nearer neighbour either side), so the spline
    // runs through the middle of the staircase, not its corners; the ends
    // of an open chain and the first point of a loop stay where they are.
    const int m = static_cast<int>(controls.size()) - 1;
    for (int k = 0; k <= m; ++k) {
      if (k == 0 || k == m) {
        controls_.push_back(mesh.positions[path[controls[k]]]);
        continue;
      }
      const double at = s[controls[k]];
      const double half = 0.5 * std::min(at - s[controls[k - 1]], s[controls[k + 1]] - at);
      constexpr int kWindowSamples = 16;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int j = 0; j < kWindowSamples; ++j)
        sum += chainPoint(mesh, path, s, at - half + 2 * half * (j + 0.5) / kWindowSamples);
      controls_.push_back(sum / kWindowSamples);
    }
    // Candidate faces per span: those within two rings of its stretch of the chain.
    std::vector<int> mark(mesh.numVertices(), 0);
    std::vector<int> faceMark(mesh.numTriangles(), -1);
    spanFaces_.resize(controls.size() - 1);
    for (std::size_t k = 0; k + 1 < controls.size(); ++k)
      for (int i = controls[k]; i <= controls[k + 1]; ++i) {
        std::vector<int> near = ringNeighbourhood(topo, path[i], 2, mark);
        near.push_back(path[i]);
        for (int v : near)
          for (int f : topo.vertexFaces[v])
            if (faceMark[f] != static_cast<int>(k)) faceMark[f] = static_cast<int>(k), spanFaces_[k].push_back(f);
      }
    for (auto& faces : spanFaces_) std::sort(faces.begin(), faces.end());
  }

  int spans() const { return static_cast<int>(spanFaces_.size()); }

  Eigen::Vector3d point(int span, double u) const {
    const int m = spans();
    const Eigen::Vector3d& p1 = controls_[span];
    const Eigen::Vector3d& p2 = controls_[span + 1];
    const Eigen::Vector3d p0 = span > 0 ? controls_[span - 1] : closed_ ? controls_[m - 1] : 2.0 * p1 - p2;
    const Eigen::Vector3d p3 = span + 1 < m ? controls_[span + 2] : closed_ ? controls_[1] : 2.0 * p2 - p1;
    return catmullRomPoint(p0, p1, p2, p3, u);
  }

  Projected project(int span, const Eigen::Vector3d& q) const {
    Projected best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int f : spanFaces_[span]) {
      const auto& t = mesh_.triangles[f];
      const Eigen::Vector3d x =
          closestPointOnTriangle(q, mesh_.positions[t[0]], mesh_.positions[t[1]], mesh_.positions[t[2]]);
      const double d = (x - q).squaredNorm();
      if (d < bestDistance) bestDistance = d, best = {f, x};
    }
    return best;
  }

  // Appends the surface points where the projected spline goes from a (at
  // u0) to b (at u1); false when it cannot be followed.
  bool trace(int span, double u0, const Projected& a, double u1, const Projected& b, int depth,
             std::vector<SurfaceCurvePoint>& out) const {
    if (a.face == b.face) return true;
    const auto& ea = topo_.faceEdges[a.face];
    const auto& eb = topo_.faceEdges[b.face];
    for (int e : ea)
      if (std::find(eb.begin(), eb.end(), e) != eb.end()) {
        out.push_back({-1, e, crossing(e, a.x, b.x)});
        return true;
      }
    const auto& ta = mesh_.triangles[a.face];
    const auto& tb = mesh_.triangles[b.face];
    for (int v : ta)
      if (std::find(tb.begin(), tb.end(), v) != tb.end()) {
        out.push_back({v, -1, 0.0});
        return true;
      }
    if (depth == 0) return false;
    const double um = 0.5 * (u0 + u1);
    const Projected m = project(span, point(span, um));
    return trace(span, u0, a, um, m, depth - 1, out) && trace(span, um, m, u1, b, depth - 1, out);
  }

 private:
  // Where the chord a -> b passes edge e: the parameter along e of the
  // closest point between the two lines.
  double crossing(int e, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const Eigen::Vector3d& p = mesh_.positions[topo_.edges[e][0]];
    const Eigen::Vector3d d1 = b - a, d2 = mesh_.positions[topo_.edges[e][1]] - p, r = a - p;
    const double aa = d1.dot(d1), bb = d1.dot(d2), cc = d2.dot(d2), dd = d1.dot(r), ee = d2.dot(r);
    const double denom = aa * cc - bb * bb;
    const double t = denom > 1e-300 ? (aa * ee - bb * dd) / denom : ee / std::max(cc, 1e-300);
    return std::clamp(t, 0.0, 1.0);
  }

  const TriMesh& mesh_;
  const MeshTopology& topo_;
  std::vector<Eigen::Vector3d> controls_;
  std::vector<std::vector<int>> spanFaces_;
  bool closed_ = false;
};

// The face that holds the chord a -> b without running along one of its
// sides; -1 for two vertices joined by an edge; -2 when there is none.
int chordFace(const TriMesh& mesh, const MeshTopology& topo, const SurfaceCurvePoint& a, const SurfaceCurvePoint& b) {
  if (a.isVertex() && b.isVertex()) return a.vertex != b.vertex && edgeBetween(topo, a.vertex, b.vertex) >= 0 ? -1 : -2;
  if (a.isVertex() != b.isVertex()) {
    const int v = a.isVertex() ? a.vertex : b.vertex;
    const int e = a.isVertex() ? b.edge : a.edge;
    if (topo.edges[e][0] == v || topo.edges[e][1] == v) return -2;
    for (int f : topo.edgeFaces[e]) {
      const auto& t = mesh.triangles[f];
      if (t[0] == v || t[1] == v || t[2] == v) return f;
    }
    return -2;
  }
  if (a.edge == b.edge) return -2;
  for (int f : topo.edgeFaces[a.edge])
    for (int g : topo.edgeFaces[b.edge])
      if (f == g) return f;
  return -2;
}

}  // namespace

std::vector<int> chordHeightControlPoints(const TriMesh& mesh, const std::vector<int>& path,
                                          const StructureLineOptions& options) {
  const int n = static_cast<int>(path.size());
  if (n < 2) return {};
  const std::vector<double> s = arcLengths(mesh, path);
  const double edge = s.back() / (n - 1);
  const bool closed = path.front() == path.back();
  const int intervals = std::max(closed ? 3 : 1, static_cast<int>(std::lround(s.back() / (options.controlSpacing * edge))));
  std::vector<int> controls{0};
  for (int k = 1, i = 0; k < intervals; ++k) {
    const double target = s.back() * k / intervals;
    while (i + 1 < n && s[i + 1] <= target) ++i;
    const int nearest = (i + 1 < n && s[i + 1] - target < target - s[i]) ? i + 1 : i;
    if (nearest > controls.back() && nearest < n - 1) controls.push_back(nearest);
  }
  controls.push_back(n - 1);
  // Chord-height refinement, each interval until its chain lies close to its chord.
  std::vector<int> refined{controls.front()};
  std::vector<std::pair<int, int>> stack;
  for (std::size_t k = controls.size() - 1; k > 0; --k) stack.push_back({controls[k - 1], controls[k]});
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    int farthest = -1;
    double height = options.chordHeight * edge;
    for (int k = i + 1; k < j; ++k) {
      const double d = distanceToSegment(mesh.positions[path[k]], mesh.positions[path[i]], mesh.positions[path[j]]);
      if (d > height) height = d, farthest = k;
    }
    if (farthest < 0) {
      refined.push_back(j);
      continue;
    }
    stack.push_back({farthest, j});
    stack.push_back({i, farthest});
  }
  return refined;
}

Eigen::Vector3d catmullRomPoint(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                const Eigen::Vector3d& p3, double u) {
  // Barry and Goldman's pyramid with centripetal knots (alpha = 1/2).
  auto knot = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::max(std::sqrt((b - a).norm()), 1e-12);
  };
  const double t0 = 0.0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
  const double t = t1 + u * (t2 - t1);
  auto mix = [t](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ta, double tb) -> Eigen::Vector3d {
    return ((tb - t) * a + (t - ta) * b) / (tb - ta);
  };
  const Eigen::Vector3d a1 = mix(p0, p1, t0, t1), a2 = mix(p1, p2, t1, t2), a3 = mix(p2, p3, t2, t3);
  const Eigen::Vector3d b1 = mix(a1, a2, t0, t2), b2 = mix(a2, a3, t1, t3);
  return mix(b1, b2, t1, t2);
}

SurfaceCurve structureLine(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path,
                           const std::function<bool(int)>& mayPassVertex, const StructureLineOptions& options) {
  if (path.size() < 3) return {};
  const std::vector<int> controls = chordHeightControlPoints(mesh, path, options);
  const std::vector<double> s = arcLengths(mesh, path);
  const double step = options.sampleSpacing * s.back() / (path.size() - 1);
  const TracedSpline spline(mesh, topo, path, s, controls);
  const int front = path.front(), back = path.back();

  // The projected spline as surface points between its ends.
  std::vector<SurfaceCurvePoint> crossings;
  Projected previous = spline.project(0, spline.point(0, 0.0));
  for (int span = 0; span < spline.spans(); ++span) {
    const double chord = s[controls[span + 1]] - s[controls[span]];
    const int samples = std::max(2, static_cast<int>(std::ceil(chord / step)));
    for (int k = 1; k <= samples; ++k) {
      const double u = static_cast<double>(k) / samples;
      const Projected next = spline.project(span, spline.point(span, u));
      if (!spline.trace(span, static_cast<double>(k - 1) / samples, previous, u, next, kMaxSubdivisions, crossings))
        return {};
      previous = next;
    }
  }

  // Crossings near a vertex go through it where the line may pass there;
  // a point met again cuts out the loop in between (seen from the key of
  // the vertex or edge it lies on).
  const int nv = mesh.numVertices();
  std::vector<SurfaceCurvePoint> points{{front, -1, 0.0}};
  std::map<int, std::size_t> seen{{front, 0}};
  auto key = [nv](const SurfaceCurvePoint& p) { return p.isVertex() ? p.vertex : nv + p.edge; };
  for (SurfaceCurvePoint p : crossings) {
    if (!p.isVertex()) {
      const int end = p.t < 0.5 ? 0 : 1;
      const int v = topo.edges[p.edge][end];
      if (std::min(p.t, 1.0 - p.t) < options.snap && v != front && v != back && mayPassVertex(v)) {
        p = {v, -1, 0.0};
      } else {
        p.t = std::clamp(p.t, kMinEdgeParameter, 1.0 - kMinEdgeParameter);
      }
    } else if (p.vertex == front || p.vertex == back || !mayPassVertex(p.vertex)) {
      continue;  // the chords on either side will be checked below
    }
    const auto it = seen.find(key(p));
    if (it != seen.end()) {
      if (it->second == 0) continue;  // back at the start: the loop cannot go
      while (points.size() > it->second + 1) seen.erase(key(points.back())), points.pop_back();
      continue;
    }
    seen[key(p)] = points.size();
    points.push_back(p);
  }
  points.push_back({back, -1, 0.0});

  // Every chord in one face and not along a side of it. Of the two points
  // of a bad chord, one goes (the edge crossing rather than a vertex) where
  // its neighbours then make a good chord; else the line is given up.
  SurfaceCurve curve;
  for (std::size_t i = 0; i + 1 < points.size();) {
    const int f = chordFace(mesh, topo, points[i], points[i + 1]);
    if (f != -2) {
      curve.faces.push_back(f);
      ++i;
      continue;
    }
    const bool dropFirst = i > 0 && chordFace(mesh, topo, points[i - 1], points[i + 1]) != -2;
    const bool dropSecond = i + 2 < points.size() && chordFace(mesh, topo, points[i], points[i + 2]) != -2;
    if (dropFirst && (!dropSecond || !points[i].isVertex())) {
      points.erase(points.begin() + static_cast<long>(i));
      curve.faces.pop_back();
      --i;
    } else if (dropSecond) {
      points.erase(points.begin() + static_cast<long>(i) + 1);
    } else {
          return {};
    }
  }
  curve.points = std::move(points);
  return curve;
}

}  // namespace plush
