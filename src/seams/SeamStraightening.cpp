#include "seams/SeamStraightening.h"

#include "parts/StructureLine.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace plush {

namespace {

// A crossing this close (fraction of the edge) to a vertex is at the vertex.
constexpr double kAtVertex = 1e-7;

double cross2(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

double cornerAngle(const TriMesh& mesh, int f, int corner) {
  const auto& t = mesh.triangles[f];
  const Eigen::Vector3d& p = mesh.positions[t[corner]];
  const Eigen::Vector3d u = mesh.positions[t[(corner + 1) % 3]] - p, v = mesh.positions[t[(corner + 2) % 3]] - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

int cornerOf(const std::array<int, 3>& t, int v) { return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1; }

// The faces around v from edge (v, from) counter-clockwise to edge (v, to),
// in that order, and the sum of their angles at v. False when the star of v
// is not a closed fan there.
bool fanBetween(const TriMesh& mesh, const MeshTopology& topo, int v, int from, int to, std::vector<int>& faces,
                double& angle) {
  faces.clear();
  angle = 0.0;
  int edgeVertex = from;
  const size_t limit = topo.vertexFaces[v].size();
  while (faces.size() < limit) {
    // The face that leaves edge (v, edgeVertex) counter-clockwise: v, edgeVertex, next.
    int face = -1, corner = -1;
    for (int f : topo.vertexFaces[v]) {
      const int c = cornerOf(mesh.triangles[f], v);
      if (mesh.triangles[f][(c + 1) % 3] == edgeVertex) { face = f; corner = c; break; }
    }
    if (face < 0) return false;
    faces.push_back(face);
    angle += cornerAngle(mesh, face, corner);
    edgeVertex = mesh.triangles[face][(corner + 2) % 3];
    if (edgeVertex == to) return true;
  }
  return false;
}

// The corridor's faces unfolded into the plane, as a sleeve: consecutive
// faces share the portal edge between them.
struct Sleeve {
  std::vector<Eigen::Vector2d> points;  // unfolded corners; one point per run of faces sharing a corner
  std::vector<int> pointVertex;         // mesh vertex of each point
  std::vector<int> faces;               // strip faces 0..m
  // Portal k (1..m) between faces k-1 and k; index 0 unused. Left and right as seen walking along the strip.
  std::vector<int> left, right, edge;
  int start = -1, end = -1;  // points of the path's ends
};

// The corridor of a path: for each inner vertex, the fan on the inside of the
// turn (the smaller angle sum; the other one where otherSide[i]), fans joined
// in order. False when a fan cannot be walked (open or non-manifold star,
// path not along edges).
bool buildCorridor(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path,
                   const std::vector<char>& otherSide, std::vector<int>& strip) {
  strip.clear();
  std::vector<int> forward, backward;
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    const int v = path[i], a = path[i - 1], b = path[i + 1];
    if (a == b) return false;
    double angleForward = 0.0, angleBackward = 0.0;
    if (!fanBetween(mesh, topo, v, a, b, forward, angleForward) ||
        !fanBetween(mesh, topo, v, b, a, backward, angleBackward))
      return false;
    if ((angleBackward < angleForward) != (otherSide[i] != 0)) forward.assign(backward.rbegin(), backward.rend());
    for (int f : forward)
      if (strip.empty() || strip.back() != f) strip.push_back(f);
  }
  return !strip.empty();
}

// Unfolds the strip face by face, keeping each face's orientation.
bool unfold(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& strip, int first, int last,
            Sleeve& s) {
  s = Sleeve();
  s.faces = strip;
  const int m = static_cast<int>(strip.size()) - 1;
  s.left.assign(m + 1, -1);
  s.right.assign(m + 1, -1);
  s.edge.assign(m + 1, -1);
  auto length = [&](int a, int b) { return (mesh.positions[a] - mesh.positions[b]).norm(); };
  auto addPoint = [&](const Eigen::Vector2d& p, int v) {
    s.points.push_back(p);
    s.pointVertex.push_back(v);
    return static_cast<int>(s.points.size()) - 1;
  };
  // The third corner of a face, left of its directed edge a -> b.
  auto apex = [&](int pa, int pb, int r) {
    const Eigen::Vector2d A = s.points[pa], B = s.points[pb];
    const double d = (B - A).norm(), la = length(s.pointVertex[pa], r), lb = length(s.pointVertex[pb], r);
    const Eigen::Vector2d dir = (B - A) / d, normal(-dir.y(), dir.x());
    const double x = (d * d + la * la - lb * lb) / (2 * d);
    return Eigen::Vector2d(A + x * dir + std::sqrt(std::max(la * la - x * x, 0.0)) * normal);
  };
  std::array<int, 3> corners;  // points of the current face's corners, in its order
  {
    const auto& t = mesh.triangles[strip[0]];
    corners[0] = addPoint(Eigen::Vector2d::Zero(), t[0]);
    corners[1] = addPoint(Eigen::Vector2d(length(t[0], t[1]), 0.0), t[1]);
    corners[2] = addPoint(apex(corners[0], corners[1], t[2]), t[2]);
  }
  for (int k = 0; k < 3; ++k)
    if (mesh.triangles[strip[0]][k] == first) s.start = corners[k];
  for (int i = 1; i <= m; ++i) {
    const int f = strip[i - 1], g = strip[i];
    int kf = -1;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        if (topo.faceEdges[f][k] == topo.faceEdges[g][j]) kf = k;
    if (kf < 0) return false;
    // Leaving f over its edge y -> z (interior on the left), z is on the left.
    const int y = corners[kf], z = corners[(kf + 1) % 3];
    s.left[i] = z;
    s.right[i] = y;
    s.edge[i] = topo.faceEdges[f][kf];
    const auto& t = mesh.triangles[g];
    const int kz = cornerOf(t, s.pointVertex[z]);
    if (kz < 0 || t[(kz + 1) % 3] != s.pointVertex[y]) return false;  // orientations disagree
    std::array<int, 3> next;
    next[kz] = z;
    next[(kz + 1) % 3] = y;
    next[(kz + 2) % 3] = addPoint(apex(z, y, t[(kz + 2) % 3]), t[(kz + 2) % 3]);
    corners = next;
  }
  for (int k = 0; k < 3; ++k)
    if (mesh.triangles[strip[m]][k] == last) s.end = corners[k];
  return s.start >= 0 && s.end >= 0;
}

// Where the curve crosses portal k: at a sleeve point, or at parameter s from
// its right end to its left end.
struct PortalCrossing {
  int point = -1;
  double s = 0.0;
  bool bend = false;  // the point is where the string bends (not a vertex it was pinned to)
};

// The funnel algorithm (string pulling): the taut string from `from` to `to`
// through portals a..b. Returns the points where it bends, ends included.
std::vector<int> pullString(const Sleeve& sl, int from, int to, int a, int b) {
  std::vector<int> L{from}, R{from};
  for (int k = a; k <= b; ++k) {
    L.push_back(sl.left[k]);
    R.push_back(sl.right[k]);
  }
  L.push_back(to);
  R.push_back(to);
  const auto& P = sl.points;
  std::vector<int> bends{from};
  int apex = from, left = from, right = from, leftIndex = 0, rightIndex = 0;
  const int n = static_cast<int>(L.size());
  for (int i = 1; i < n; ++i) {
    const int l = L[i], r = R[i];
    const Eigen::Vector2d A = P[apex];
    // A side that is the apex itself bounds nothing: the string is at the apex
    // for every portal around it.
    if (cross2(P[right] - A, P[r] - A) >= 0.0) {  // r tightens the right side
      if (apex == right || apex == left || cross2(P[left] - A, P[r] - A) < 0.0) {
        right = r;
        rightIndex = i;
      } else {  // right crosses over left: the string bends at left
        bends.push_back(left);
        apex = left;
        right = left;
        rightIndex = leftIndex;
        i = leftIndex;
        continue;
      }
    }
    if (cross2(P[left] - A, P[l] - A) <= 0.0) {  // l tightens the left side
      if (apex == left || apex == right || cross2(P[right] - A, P[l] - A) > 0.0) {
        left = l;
        leftIndex = i;
      } else {
        bends.push_back(right);
        apex = right;
        left = right;
        leftIndex = rightIndex;
        i = rightIndex;
        continue;
      }
    }
  }
  if (bends.back() != to) bends.push_back(to);
  return bends;
}

struct SegmentContext {
  const Sleeve* sleeve;           // set per corridor
  const std::vector<int>* owner;  // per mesh vertex: the segment it is on, -1 none, -2 several
  int segment, first, last;       // this segment and its end nodes
  double snap;

  // The curve may pass through a vertex of no other segment, not its own end nodes.
  bool forbidden(int v) const {
    return ((*owner)[v] != -1 && (*owner)[v] != segment) || v == first || v == last;
  }
  bool ownInner(int v) const { return (*owner)[v] == segment && v != first && v != last; }
};

// Shortest path from `from` to `to` through portals a..b into `out`. Where it
// passes through or near a forbidden vertex, it is pinned to the segment's own
// vertex on that portal; where it crosses an edge near an allowed vertex, it
// is pinned to that vertex; both halves are then solved again.
void solveInterval(const SegmentContext& c, int from, int to, int a, int b, std::vector<PortalCrossing>& out) {
  if (a > b) return;
  const Sleeve& sl = *c.sleeve;
  const auto bends = pullString(sl, from, to, a, b);
  size_t j = 0;
  for (int k = a; k <= b; ++k) {
    const int l = sl.left[k], r = sl.right[k];
    PortalCrossing x;
    if (bends[j] == l || bends[j] == r) {
      x.point = bends[j];
      x.bend = true;
    } else if (j + 1 < bends.size() && (bends[j + 1] == l || bends[j + 1] == r)) {
      x.point = bends[++j];
      x.bend = true;
    } else {
      const Eigen::Vector2d p = sl.points[bends[j]], d = sl.points[bends[std::min(j + 1, bends.size() - 1)]] - p;
      const Eigen::Vector2d R = sl.points[r], portal = sl.points[l] - R;
      const double denom = cross2(portal, d);
      x.s = std::abs(denom) > 0 ? std::clamp(cross2(p - R, d) / denom, 0.0, 1.0) : 0.5;
    }
    out[k] = x;
  }
  // The first portal at or within snapping distance of a forbidden vertex,
  // else the crossing nearest to an allowed vertex.
  int pinPortal = -1, pinPoint = -1;
  double nearest = std::max(c.snap, kAtVertex);
  for (int k = a; k <= b && pinPoint < 0; ++k) {
    const int l = sl.left[k], r = sl.right[k];
    const PortalCrossing& x = out[k];
    int at = x.point;
    if (at < 0 && std::min(x.s, 1.0 - x.s) < nearest) at = x.s < 0.5 ? r : l;
    if (at >= 0 && c.forbidden(sl.pointVertex[at])) {
      const int other = at == l ? r : l;
      if (!c.ownInner(sl.pointVertex[other])) return;  // cannot happen on a corridor: left to the conflict check
      pinPortal = k;
      pinPoint = other;
    }
  }
  if (pinPoint < 0) {
    for (int k = a; k <= b; ++k) {
      const PortalCrossing& x = out[k];
      if (x.point >= 0) continue;
      const double fraction = std::min(x.s, 1.0 - x.s);
      const int at = x.s < 0.5 ? sl.right[k] : sl.left[k];
      if (fraction < nearest && !c.forbidden(sl.pointVertex[at])) {
        nearest = fraction;
        pinPortal = k;
        pinPoint = at;
      }
    }
  }
  if (pinPoint < 0) return;
  // The run of portals around pinPortal that has the pinned point as an end.
  auto hasPin = [&](int k) { return sl.left[k] == pinPoint || sl.right[k] == pinPoint; };
  int first = pinPortal, last = pinPortal;
  while (first > a && hasPin(first - 1)) --first;
  while (last < b && hasPin(last + 1)) ++last;
  for (int k = first; k <= last; ++k) out[k] = PortalCrossing{pinPoint, 0.0};
  solveInterval(c, from, pinPoint, a, first - 1, out);
  solveInterval(c, pinPoint, to, last + 1, b, out);
}

struct CorridorPath {
  SurfaceCurve curve;      // empty when the corridor cannot be built
  double length = INFINITY;
  std::vector<int> bends;  // path indices of the segment's own vertices where the string bends
};

// The straightened curve of one segment on the input mesh, in the corridor
// with the fans of `otherSide` on the other side of the path.
CorridorPath shortestPathInCorridor(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path,
                                    const std::vector<char>& otherSide, const SegmentContext& context0) {
  CorridorPath result;
  std::vector<int> strip;
  Sleeve sleeve;
  if (!buildCorridor(mesh, topo, path, otherSide, strip) ||
      !unfold(mesh, topo, strip, path.front(), path.back(), sleeve))
    return result;
  const int m = static_cast<int>(strip.size()) - 1;
  std::vector<PortalCrossing> crossings(m + 1);
  SegmentContext context = context0;
  context.sleeve = &sleeve;
  solveInterval(context, sleeve.start, sleeve.end, 1, m, crossings);

  SurfaceCurve& curve = result.curve;
  auto add = [&](const SurfaceCurvePoint& p, int face) {
    if (p.isVertex() && !curve.points.empty() && curve.points.back().vertex == p.vertex) return;
    if (!curve.points.empty()) curve.faces.push_back(face);
    curve.points.push_back(p);
  };
  add({path.front(), -1, 0.0}, -1);
  for (int k = 1; k <= m; ++k) {
    const PortalCrossing& x = crossings[k];
    if (x.point >= 0) {
      const int v = sleeve.pointVertex[x.point];
      if (x.bend && context.ownInner(v) && (curve.points.back().vertex != v))
        for (size_t i = 1; i + 1 < path.size(); ++i)
          if (path[i] == v) result.bends.push_back(static_cast<int>(i));
      add({v, -1, 0.0}, strip[k - 1]);
    } else {
      const int e = sleeve.edge[k];
      const bool rightIsFirst = sleeve.pointVertex[sleeve.right[k]] == topo.edges[e][0];
      add({-1, e, rightIsFirst ? x.s : 1.0 - x.s}, strip[k - 1]);
    }
  }
  add({path.back(), -1, 0.0}, strip[m]);
  for (size_t k = 0; k < curve.faces.size(); ++k)
    if (curve.points[k].isVertex() && curve.points[k + 1].isVertex()) curve.faces[k] = -1;
  result.length = surfaceCurveLength(mesh, topo, curve);
  return result;
}

// The shortest path in the segment's corridor; with `flipAtBends`, fans where
// it bends at the segment's own vertices are tried on the other side of the
// path, all at once, else one by one, while the curve gets shorter.
SurfaceCurve straightenSegment(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path,
                               const SegmentContext& context, bool flipAtBends) {
  std::vector<char> otherSide(path.size(), 0);
  CorridorPath best = shortestPathInCorridor(mesh, topo, path, otherSide, context);
  constexpr int kMaxRounds = 8;
  for (int round = 0; flipAtBends && !best.bends.empty() && round < kMaxRounds; ++round) {
    std::vector<char> all = otherSide;
    for (int i : best.bends) all[i] ^= 1;
    CorridorPath trial = shortestPathInCorridor(mesh, topo, path, all, context);
    if (trial.length < best.length * (1.0 - 1e-12)) {
      best = std::move(trial);
      otherSide = std::move(all);
      continue;
    }
    bool improved = false;
    for (int i : std::vector<int>(best.bends)) {
      otherSide[i] ^= 1;
      trial = shortestPathInCorridor(mesh, topo, path, otherSide, context);
      if (trial.length < best.length * (1.0 - 1e-12)) {
        best = std::move(trial);
        improved = true;
      } else {
        otherSide[i] ^= 1;
      }
    }
    if (!improved) break;
  }
  return best.curve;
}

SurfaceCurve edgePathCurve(const std::vector<int>& path) {
  SurfaceCurve curve;
  for (int v : path) curve.points.push_back({v, -1, 0.0});
  curve.faces.assign(path.size() - 1, -1);
  return curve;
}

}  // namespace

StraightenedSeams straightenSeams(const TriMesh& mesh, const MeshTopology& topo,
                                  const std::vector<SeamSegment>& segments, const StraightenOptions& options) {
  const int nv = mesh.numVertices();
  const int ns = static_cast<int>(segments.size());
  StraightenedSeams result;
  result.straightened.assign(ns, false);
  result.structureLine.assign(ns, false);
  result.curves.resize(ns);
  std::vector<SurfaceCurve> fallback(ns);  // per structure line: the taut string, or empty
  result.segmentLengthBefore.assign(ns, 0.0);
  result.segmentLengthAfter.assign(ns, 0.0);

  // Which segment each vertex is on: -1 none, -2 several.
  std::vector<int> owner(nv, -1);
  for (int s = 0; s < ns; ++s)
    for (int v : segments[s].vertices) owner[v] = owner[v] == -1 || owner[v] == s ? s : -2;

  std::vector<SurfaceCurve> original(ns);
  for (int s = 0; s < ns; ++s) {
    const auto& path = segments[s].vertices;
    original[s] = edgePathCurve(path);
    result.curves[s] = original[s];
    result.segmentLengthBefore[s] = surfaceCurveLength(mesh, topo, original[s]);
    result.segmentLengthAfter[s] = result.segmentLengthBefore[s];
    if (path.size() < 3 || ((segments[s].kinds & kTexture) && options.keepTexture)) continue;
    if (s < static_cast<int>(options.keepOnEdges.size()) && options.keepOnEdges[s]) continue;
    const SegmentContext context{nullptr, &owner, s, path.front(), path.back(), options.snap};
    SurfaceCurve taut = straightenSegment(mesh, topo, path, context, options.flipAtBends);
    if (!taut.points.empty() && !(surfaceCurveLength(mesh, topo, taut) < result.segmentLengthBefore[s] * (1.0 - 1e-12)))
      taut = {};  // nothing to gain
    if ((segments[s].kinds & options.structureLineKinds) && !(segments[s].kinds & kTexture)) {
      StructureLineOptions lineOptions;
      lineOptions.snap = options.snap;
      SurfaceCurve line = structureLine(mesh, topo, path, [&](int v) { return !context.forbidden(v); }, lineOptions);
      if (!line.points.empty() && findCurveConflicts(mesh, topo, {line}).empty()) {
        fallback[s] = std::move(taut);
        taut = std::move(line);
        result.structureLine[s] = true;
      }
    }
    if (taut.points.empty()) continue;
    result.segmentLengthAfter[s] = surfaceCurveLength(mesh, topo, taut);
    result.curves[s] = std::move(taut);
    result.straightened[s] = true;
  }

  // Conflicts: keep the segment that gains less on its edges, until none is
  // left; a structure line falls back to its taut string first.
  while (true) {
    std::vector<std::pair<int, int>> conflicts;
    for (const auto& c : findCurveConflicts(mesh, topo, result.curves))
      if (result.straightened[c.first] || result.straightened[c.second]) conflicts.push_back(c);
    if (conflicts.empty()) break;
    std::vector<char> reverted(ns, 0);
    for (const auto& [i, j] : conflicts) {
      if (reverted[i] || reverted[j]) continue;
      int loser = i;
      if (i != j) {
        if (!result.straightened[i]) loser = j;
        else if (result.straightened[j]) {
          const double gainI = result.segmentLengthBefore[i] - result.segmentLengthAfter[i];
          const double gainJ = result.segmentLengthBefore[j] - result.segmentLengthAfter[j];
          loser = gainJ <= gainI ? j : i;
        }
      }
      reverted[loser] = 1;
      result.structureLine[loser] = false;
      if (!fallback[loser].points.empty()) {
        result.curves[loser] = std::move(fallback[loser]);
        fallback[loser] = {};
        result.segmentLengthAfter[loser] = surfaceCurveLength(mesh, topo, result.curves[loser]);
        continue;
      }
      result.straightened[loser] = false;
      result.curves[loser] = original[loser];
      result.segmentLengthAfter[loser] = result.segmentLengthBefore[loser];
    }
  }

  // Refine along the straightened curves; kept segments are edge paths already.
  std::vector<SurfaceCurve> moved;
  std::vector<int> movedSegment;
  for (int s = 0; s < ns; ++s)
    if (result.straightened[s]) {
      moved.push_back(result.curves[s]);
      movedSegment.push_back(s);
    }
  RefinedMesh refined = refineAlongCurves(mesh, topo, moved);
  result.mesh = std::move(refined.mesh);
  result.parentTriangle = std::move(refined.parentTriangle);
  result.newVertexEdge = std::move(refined.newVertexEdge);
  result.newVertexT = std::move(refined.newVertexT);
  result.paths.resize(ns);
  for (int s = 0; s < ns; ++s) result.paths[s] = segments[s].vertices;
  for (size_t i = 0; i < moved.size(); ++i) result.paths[movedSegment[i]] = std::move(refined.curveVertices[i]);
  for (int s = 0; s < ns; ++s) {
    result.lengthBefore += result.segmentLengthBefore[s];
    result.lengthAfter += result.segmentLengthAfter[s];
  }
  return result;
}

double zigZagRatio(const StraightenedSeams& seams) {
  return seams.lengthAfter > 0 ? seams.lengthBefore / seams.lengthAfter : 1.0;
}

double zigZagRatio(const StraightenedSeams& seams, int segment) {
  const double after = seams.segmentLengthAfter[segment];
  return after > 0 ? seams.segmentLengthBefore[segment] / after : 1.0;
}

}  // namespace plush
