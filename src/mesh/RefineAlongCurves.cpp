#include "mesh/RefineAlongCurves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace plush {

namespace {

// Two crossings of one edge closer than this (in t) count as the same point.
constexpr double kSamePoint = 1e-9;

bool isClosed(const SurfaceCurve& c) {
  return c.points.size() >= 2 && c.points.front().isVertex() && c.points.front().vertex == c.points.back().vertex;
}

// Position of a point on the boundary of face f, going round it from corner 0:
// corner k at k, a point on side k (corner k to k + 1) at k + s. NaN when the
// point is not on the face.
double boundaryPosition(const TriMesh& mesh, const MeshTopology& topo, int f, const SurfaceCurvePoint& p) {
  const auto& tri = mesh.triangles[f];
  for (int k = 0; k < 3; ++k) {
    if (p.isVertex()) {
      if (tri[k] == p.vertex) return k;
    } else if (topo.faceEdges[f][k] == p.edge) {
      const double s = topo.edges[p.edge][0] == tri[k] ? p.t : 1.0 - p.t;
      return k + s;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// A chord whose two ends lie on one side of the face runs along that side.
bool onOneSide(double a, double b) {
  for (int k = 0; k < 3; ++k) {
    auto onSide = [k](double p) { return (p >= k && p <= k + 1) || (k == 2 && p == 0.0); };
    if (onSide(a) && onSide(b)) return true;
  }
  return false;
}

// Chords (a, b) and (c, d) of a convex polygon, as boundary positions, cross
// when exactly one of c, d lies strictly inside the arc (a, b) and the other
// strictly outside. Shared ends do not count here (other rules see them).
bool chordsCross(double a, double b, double c, double d) {
  if (a > b) std::swap(a, b);
  auto side = [&](double p) { return p > a && p < b ? 1 : (p < a || p > b ? -1 : 0); };
  return side(c) * side(d) < 0;
}

struct FaceChord {
  int face;
  int curve;
  double a, b;  // boundary positions
};

}  // namespace

Eigen::Vector3d surfacePointPosition(const TriMesh& mesh, const MeshTopology& topo, const SurfaceCurvePoint& p) {
  if (p.isVertex()) return mesh.positions[p.vertex];
  const auto& e = topo.edges[p.edge];
  return (1.0 - p.t) * mesh.positions[e[0]] + p.t * mesh.positions[e[1]];
}

double surfaceCurveLength(const TriMesh& mesh, const MeshTopology& topo, const SurfaceCurve& curve) {
  double length = 0.0;
  for (size_t k = 0; k + 1 < curve.points.size(); ++k)
    length += (surfacePointPosition(mesh, topo, curve.points[k]) -
               surfacePointPosition(mesh, topo, curve.points[k + 1])).norm();
  return length;
}

std::vector<std::pair<int, int>> findCurveConflicts(const TriMesh& mesh, const MeshTopology& topo,
                                                    const std::vector<SurfaceCurve>& curves) {
  std::vector<std::pair<int, int>> conflicts;
  auto conflict = [&](int i, int j) { conflicts.emplace_back(std::min(i, j), std::max(i, j)); };

  struct VertexUse { int vertex, curve; bool end; };
  struct EdgeUse { int edge; double t; int curve; };  // t < 0: the curve runs along the edge
  std::vector<VertexUse> vertexUses;
  std::vector<EdgeUse> edgeUses;
  std::vector<FaceChord> chords;

  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    const auto& pts = curves[c].points;
    if (pts.size() < 2 || curves[c].faces.size() + 1 != pts.size()) {
      conflict(c, c);
      continue;
    }
    const bool closed = isClosed(curves[c]);
    const size_t count = closed ? pts.size() - 1 : pts.size();
    for (size_t k = 0; k < count; ++k) {
      const auto& p = pts[k];
      if (p.isVertex()) {
        vertexUses.push_back({p.vertex, c, k == 0 || k + 1 == pts.size()});
      } else if (p.edge < 0 || p.edge >= topo.numEdges() || !(p.t > kSamePoint && p.t < 1.0 - kSamePoint)) {
        conflict(c, c);
      } else {
        edgeUses.push_back({p.edge, p.t, c});
      }
    }
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      const auto &p = pts[k], &q = pts[k + 1];
      if (p.isVertex() && q.isVertex()) {
        const int e = p.vertex == q.vertex ? -1 : edgeBetween(topo, p.vertex, q.vertex);
        if (e < 0) conflict(c, c);
        else edgeUses.push_back({e, -1.0, c});
        continue;
      }
      const int f = curves[c].faces[k];
      if (f < 0 || f >= mesh.numTriangles()) {
        conflict(c, c);
        continue;
      }
      const double a = boundaryPosition(mesh, topo, f, p), b = boundaryPosition(mesh, topo, f, q);
      if (std::isnan(a) || std::isnan(b) || onOneSide(a, b)) {
        conflict(c, c);
        continue;
      }
      chords.push_back({f, c, a, b});
    }
  }

  // Vertices: shared only as ends of both curves.
  std::sort(vertexUses.begin(), vertexUses.end(), [](const VertexUse& x, const VertexUse& y) {
    return std::tie(x.vertex, x.curve, x.end) < std::tie(y.vertex, y.curve, y.end);
  });
  for (size_t i = 0; i < vertexUses.size();) {
    size_t j = i;
    while (j < vertexUses.size() && vertexUses[j].vertex == vertexUses[i].vertex) ++j;
    for (size_t a = i; a < j; ++a)
      for (size_t b = a + 1; b < j; ++b) {
        const auto &x = vertexUses[a], &y = vertexUses[b];
        if (x.curve == y.curve || !x.end || !y.end) conflict(x.curve, y.curve);
      }
    i = j;
  }

  // Edges: a crossing point is used once; an edge that is run along is neither
  // crossed nor run along by anything else.
  std::sort(edgeUses.begin(), edgeUses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.edge, x.t, x.curve) < std::tie(y.edge, y.t, y.curve);
  });
  for (size_t i = 0; i < edgeUses.size();) {
    size_t j = i;
    while (j < edgeUses.size() && edgeUses[j].edge == edgeUses[i].edge) ++j;
    for (size_t a = i; a < j; ++a) {
      if (edgeUses[a].t < 0) {
        for (size_t b = i; b < j; ++b)
          if (b != a && (edgeUses[b].t >= 0 || b > a)) conflict(edgeUses[a].curve, edgeUses[b].curve);
      } else if (a + 1 < j && edgeUses[a + 1].t - edgeUses[a].t < kSamePoint) {
        conflict(edgeUses[a].curve, edgeUses[a + 1].curve);
      }
    }
    i = j;
  }

  // Chords in one face must not cross.
  std::sort(chords.begin(), chords.end(), [](const FaceChord& x, const FaceChord& y) {
    return std::tie(x.face, x.curve, x.a, x.b) < std::tie(y.face, y.curve, y.a, y.b);
  });
  for (size_t i = 0; i < chords.size();) {
    size_t j = i;
    while (j < chords.size() && chords[j].face == chords[i].face) ++j;
    for (size_t a = i; a < j; ++a)
      for (size_t b = a + 1; b < j; ++b)
        if (chordsCross(chords[a].a, chords[a].b, chords[b].a, chords[b].b))
          conflict(chords[a].curve, chords[b].curve);
    i = j;
  }

  std::sort(conflicts.begin(), conflicts.end());
  conflicts.erase(std::unique(conflicts.begin(), conflicts.end()), conflicts.end());
  return conflicts;
}

namespace {

// Smallest angle of a triangle, or -1 when it has (numerically) no area.
double minAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, bc = c - b, ca = a - c;
  const double longest = std::max({ab.squaredNorm(), bc.squaredNorm(), ca.squaredNorm()});
  const double twiceArea = ab.cross(-ca).norm();
  if (!(twiceArea > 1e-12 * longest)) return -1.0;
  auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return std::atan2(u.cross(v).norm(), u.dot(v)); };
  return std::min({angle(ab, -ca), angle(bc, -ab), angle(ca, -bc)});
}

// Triangulates a convex polygon (corners in order, collinear ones allowed)
// maximising the smallest angle; appends the triangles in the polygon's
// orientation. Returns false when every triangulation has a degenerate triangle.
bool triangulateConvexCell(const std::vector<int>& cell, const std::vector<Eigen::Vector3d>& positions,
                           std::vector<std::array<int, 3>>& out) {
  const int n = static_cast<int>(cell.size());
  if (n == 3) {
    if (minAngle(positions[cell[0]], positions[cell[1]], positions[cell[2]]) <= 0) return false;
    out.push_back({cell[0], cell[1], cell[2]});
    return true;
  }
  // best[i][j]: the best smallest angle over triangulations of cell[i..j].
  std::vector<double> best(n * n, std::numeric_limits<double>::infinity());
  std::vector<int> split(n * n, -1);
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      double value = -2.0;
      for (int k = i + 1; k < j; ++k) {
        const double q = std::min({best[i * n + k], best[k * n + j],
                                   minAngle(positions[cell[i]], positions[cell[k]], positions[cell[j]])});
        if (q > value) { value = q; split[i * n + j] = k; }
      }
      best[i * n + j] = value;
    }
  if (best[n - 1] <= 0) return false;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int k = split[i * n + j];
    out.push_back({cell[i], cell[k], cell[j]});
    stack.push_back({k, j});
    stack.push_back({i, k});
  }
  return true;
}

}  // namespace

RefinedMesh refineAlongCurves(const TriMesh& mesh, const MeshTopology& topo, const std::vector<SurfaceCurve>& curves) {
  if (const auto conflicts = findCurveConflicts(mesh, topo, curves); !conflicts.empty())
    throw std::invalid_argument("refineAlongCurves: curves " + std::to_string(conflicts[0].first) + " and " +
                                std::to_string(conflicts[0].second) + " conflict");
  const int nv = mesh.numVertices(), nf = mesh.numTriangles(), ne = topo.numEdges();
  RefinedMesh out;
  TriMesh& refined = out.mesh;
  refined.positions = mesh.positions;

  // New vertices, numbered by (edge, t).
  struct Crossing { int edge; double t; int curve, point; };
  std::vector<Crossing> crossings;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    for (int k = 0; k < static_cast<int>(curves[c].points.size()); ++k)
      if (!curves[c].points[k].isVertex()) crossings.push_back({curves[c].points[k].edge, curves[c].points[k].t, c, k});
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& x, const Crossing& y) { return std::tie(x.edge, x.t) < std::tie(y.edge, y.t); });
  std::vector<int> edgeFirst(ne + 1, 0);  // new vertices of edge e: nv + edgeFirst[e] .. nv + edgeFirst[e + 1] - 1
  out.curveVertices.resize(curves.size());
  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    out.curveVertices[c].resize(curves[c].points.size());
    for (size_t k = 0; k < curves[c].points.size(); ++k) out.curveVertices[c][k] = curves[c].points[k].vertex;
  }
  for (int i = 0; i < static_cast<int>(crossings.size()); ++i) {
    const auto& x = crossings[i];
    const auto& e = topo.edges[x.edge];
    refined.positions.push_back((1.0 - x.t) * mesh.positions[e[0]] + x.t * mesh.positions[e[1]]);
    out.newVertexEdge.push_back(e);
    out.newVertexT.push_back(x.t);
    out.curveVertices[x.curve][x.point] = nv + i;
    ++edgeFirst[x.edge + 1];
  }
  for (int e = 0; e < ne; ++e) edgeFirst[e + 1] += edgeFirst[e];

  // Chords per face, as refined vertex pairs.
  struct Chord { int face, a, b; };
  std::vector<Chord> chords;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    for (size_t k = 0; k + 1 < curves[c].points.size(); ++k)
      if (!curves[c].points[k].isVertex() || !curves[c].points[k + 1].isVertex())
        chords.push_back({curves[c].faces[k], out.curveVertices[c][k], out.curveVertices[c][k + 1]});
  std::stable_sort(chords.begin(), chords.end(), [](const Chord& x, const Chord& y) { return x.face < y.face; });

  const bool hasLabel = !mesh.faceLabel.empty(), hasSource = !mesh.sourceFace.empty();
  auto emit = [&](const std::array<int, 3>& t, int parent) {
    refined.triangles.push_back(t);
    out.parentTriangle.push_back(parent);
    refined.faceLabel.push_back(hasLabel ? mesh.faceLabel[parent] : 0);
    refined.sourceFace.push_back(hasSource ? mesh.sourceFace[parent] : parent);
  };

  size_t nextChord = 0;
  std::vector<int> boundary;
  std::vector<std::vector<int>> cells;
  for (int f = 0; f < nf; ++f) {
    const size_t chordBegin = nextChord;
    while (nextChord < chords.size() && chords[nextChord].face == f) ++nextChord;
    const auto& tri = mesh.triangles[f];
    bool split = nextChord > chordBegin;
    for (int e : topo.faceEdges[f]) split = split || edgeFirst[e + 1] > edgeFirst[e];
    if (!split) {
      emit(tri, f);
      continue;
    }
    // The face's boundary in its own orientation, with the split points of its sides.
    boundary.clear();
    for (int k = 0; k < 3; ++k) {
      const int e = topo.faceEdges[f][k];
      boundary.push_back(tri[k]);
      const int first = nv + edgeFirst[e], last = nv + edgeFirst[e + 1];
      if (topo.edges[e][0] == tri[k])
        for (int v = first; v < last; ++v) boundary.push_back(v);
      else
        for (int v = last - 1; v >= first; --v) boundary.push_back(v);
    }
    // Non-crossing chords cut the (convex) face into convex cells.
    cells.assign(1, boundary);
    for (size_t c = chordBegin; c < nextChord; ++c) {
      bool done = false;
      for (size_t i = 0; i < cells.size() && !done; ++i) {
        auto& cell = cells[i];
        const auto ia = std::find(cell.begin(), cell.end(), chords[c].a);
        const auto ib = std::find(cell.begin(), cell.end(), chords[c].b);
        if (ia == cell.end() || ib == cell.end()) continue;
        int pa = static_cast<int>(ia - cell.begin()), pb = static_cast<int>(ib - cell.begin());
        if (pa > pb) std::swap(pa, pb);
        const int n = static_cast<int>(cell.size());
        // Neighbours in this cell: the chord is a side of it already (two
        // curves along one chord), and the curve's path has its edge.
        if (pb - pa < 2 || pb - pa > n - 2) {
          done = true;
          continue;
        }
        std::vector<int> inner(cell.begin() + pa, cell.begin() + pb + 1);
        std::vector<int> outer(cell.begin() + pb, cell.end());
        outer.insert(outer.end(), cell.begin(), cell.begin() + pa + 1);
        cell = std::move(inner);
        cells.push_back(std::move(outer));
        done = true;
      }
      if (!done) throw std::invalid_argument("refineAlongCurves: a chord of face " + std::to_string(f) + " cuts no cell");
    }
    for (const auto& cell : cells) {
      std::vector<std::array<int, 3>> tris;
      if (!triangulateConvexCell(cell, refined.positions, tris))
        throw std::invalid_argument("refineAlongCurves: a cell of face " + std::to_string(f) + " has no area");
      for (const auto& t : tris) emit(t, f);
    }
  }

  refined.sourceVertex.resize(refined.positions.size(), -1);
  for (int v = 0; v < nv; ++v) refined.sourceVertex[v] = mesh.sourceVertex.empty() ? v : mesh.sourceVertex[v];
  return out;
}

}  // namespace plush
