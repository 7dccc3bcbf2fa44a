#include "seams/ApplySeamEdits.h"

#include "seams/Pieces.h"
#include "seams/ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace plush {
namespace {

Eigen::Vector3d toVector(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The segment of `segments` nearest `point` among those `eligible` takes,
// within kSeamEditReach; -1 when none is that close.
template <class Eligible>
int nearestSegment(const TriMesh& mesh, const std::vector<SeamSegment>& segments, const Eigen::Vector3d& point,
                   Eligible&& eligible) {
  int best = -1;
  double bestDistance = kSeamEditReach;
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    if (!eligible(segments[s])) continue;
    const auto& v = segments[s].vertices;
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      const double d = distanceToSegment(point, mesh.positions[v[k]], mesh.positions[v[k + 1]]);
      if (d <= bestDistance) bestDistance = d, best = s;
    }
  }
  return best;
}

std::string kindName(std::uint8_t kinds) {
  if (kinds & kLocked) return "locked";
  if (kinds & kTexture) return "texture";
  if (kinds & kSegmentation) return "part-boundary";
  if (kinds & kCut) return "cut";
  return "structural";
}

std::string pointText(const std::array<double, 3>& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p[0], p[1], p[2]);
  return text;
}

std::string limitText(const SeamRemovalOptions& options) {
  char text[96];
  std::snprintf(text, sizeof text, "the limits are h = %g and mean distortion %g", options.maxAreaChange,
                options.maxMeanDistortion);
  return text;
}

// Every piece next to `edges` under the seams `kinds` passes checkPiece, or
// the first failing verdict's reason.
std::string failingPieceReason(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                               const std::vector<int>& edges, const SeamRemovalOptions& options) {
  const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
  std::set<int> touched;
  for (int e : edges)
    for (int f : topo.edgeFaces[e]) touched.insert(pieces.facePiece[f]);
  for (int id : touched) {
    const PieceVerdict verdict =
        checkPiece(mesh, topo, pieces.faces[id], kinds, options.maxAreaChange, options.maxMeanDistortion);
    if (!verdict.ok) return verdict.reason;
  }
  return "";
}

SeamEditOutcome removeNearest(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                              const std::vector<int>& nodes, const SeamEdit& edit, const SeamRemovalOptions& options,
                              std::vector<std::uint8_t>& kept) {
  const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kept, w, nodes);
  const int s = nearestSegment(mesh, segments, toVector(edit.point), [](const SeamSegment&) { return true; });
  const std::string where = " near " + pointText(edit.point);
  if (s < 0) return {edit, false, "no seam of the removal" + where + " (seams added later to keep a piece flat stay)"};
  const SeamSegment& segment = segments[s];
  if (segment.kinds & (kTexture | kLocked))
    return {edit, false, "the " + kindName(segment.kinds) + " seam" + where + " stays (" +
                       (segment.kinds & kLocked ? "unlock it first: undo the lock" : "texture seams are never removed") +
                       ")"};
  if (segment.kinds & options.keptKinds) return {edit, false, "part boundaries are kept (keep_part_boundaries)"};
  std::vector<std::pair<int, std::uint8_t>> saved;
  std::vector<int> ends;
  for (int e : segment.edges) {
    saved.push_back({e, kept[e]});
    kept[e] = 0;
    for (int v : topo.edges[e]) ends.push_back(v);
  }
  if (options.pruneDarts) pruneDanglingSeams(topo, kept, ends, &saved);
  std::vector<int> changed;
  for (auto [e, k] : saved) changed.push_back(e);
  const std::string reason = failingPieceReason(mesh, topo, kept, changed, options);
  if (!reason.empty()) {
    for (auto [e, k] : saved) kept[e] = k;
    return {edit, false, "removing the " + kindName(segment.kinds) + " seam" + where +
                       " was refused: the piece it leaves would not lie flat (" + reason + "; " + limitText(options) +
                       ")"};
  }
  return {edit, true, "removed the " + kindName(segment.kinds) + " seam" + where + " (" + std::to_string(saved.size()) +
                    " edges)"};
}

SeamEditOutcome restoreNearest(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                               const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                               const SeamEdit& edit, const SeamRemovalOptions& options,
                               std::vector<std::uint8_t>& kept) {
  const std::vector<SeamSegment> segments = seamSegments(mesh, topo, candidates, w, nodes);
  const int s = nearestSegment(mesh, segments, toVector(edit.point), [&](const SeamSegment& segment) {
    for (int e : segment.edges)
      if (!kept[e]) return true;
    return false;
  });
  const std::string where = " near " + pointText(edit.point);
  if (s < 0) return {edit, false, "no removed candidate seam" + where};
  const SeamSegment& segment = segments[s];
  // A segment alone often ends inside a piece (its nodes were junctions of
  // candidates that are gone), and a slit with two free ends is a hole, not
  // a seam: each free end is joined to the kept seams along the cheapest
  // removed candidates.
  std::vector<char> onKept(mesh.numVertices(), 0);
  std::vector<int> keptVertices;
  for (int e = 0; e < topo.numEdges(); ++e)
    if (kept[e])
      for (int v : topo.edges[e])
        if (!onKept[v]) onKept[v] = 1, keptVertices.push_back(v);
  std::vector<int> edges = segment.edges;
  std::vector<std::uint8_t> unusable(topo.numEdges(), 1);
  for (int e = 0; e < topo.numEdges(); ++e) unusable[e] = !(candidates[e] && !kept[e]);
  for (int e : segment.edges) unusable[e] = 1;
  const std::vector<char> anywhere(mesh.numVertices(), 1);
  for (int end : {segment.vertices.front(), segment.vertices.back()}) {
    if (onKept[end] || keptVertices.empty()) continue;
    for (int e : shortestPathBetweenSets(topo, w, {end}, keptVertices, anywhere, unusable)) {
      edges.push_back(e);
      unusable[e] = 1;
    }
  }
  std::vector<std::pair<int, std::uint8_t>> saved;
  for (int e : edges) {
    saved.push_back({e, kept[e]});
    kept[e] |= candidates[e];
  }
  const std::string reason = failingPieceReason(mesh, topo, kept, edges, options);
  if (!reason.empty()) {
    for (auto [e, k] : saved) kept[e] = k;
    return {edit, false, "restoring the candidate" + where + " was refused: a piece it cuts would not lie flat (" + reason +
                       "; " + limitText(options) + ")"};
  }
  return {edit, true, "restored the " + kindName(segment.kinds) + " candidate" + where + " (" +
                    std::to_string(edges.size()) + " edges)"};
}

}  // namespace

void lockSeamSegments(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                      const std::vector<int>& nodes, const std::vector<SeamEdit>& edits,
                      std::vector<std::uint8_t>& kinds, std::vector<SeamEditOutcome>& outcomes) {
  outcomes.resize(edits.size());
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (edits[i].action != SeamEdit::Action::Lock) continue;
    // Numbered anew after each lock: a locked segment ends where its kind changes.
    const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
    const std::string where = " near " + pointText(edits[i].point);
    const int s = nearestSegment(mesh, segments, toVector(edits[i].point),
                                 [](const SeamSegment& segment) { return !(segment.kinds & kLocked); });
    if (s < 0) {
      outcomes[i] = {edits[i], false, "no unlocked candidate seam" + where};
      continue;
    }
    for (int e : segments[s].edges) kinds[e] |= kLocked;
    outcomes[i] = {edits[i], true, "locked the " + kindName(segments[s].kinds) + " seam" + where + " (" +
                             std::to_string(segments[s].edges.size()) + " edges)"};
  }
}

void applySeamRemovalsAndRestores(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                  const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                                  const std::vector<SeamEdit>& edits, const SeamRemovalOptions& options,
                                  std::vector<std::uint8_t>& kept, std::vector<SeamEditOutcome>& outcomes) {
  outcomes.resize(edits.size());
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (edits[i].action == SeamEdit::Action::Remove)
      outcomes[i] = removeNearest(mesh, topo, w, nodes, edits[i], options, kept);
    else if (edits[i].action == SeamEdit::Action::Restore)
      outcomes[i] = restoreNearest(mesh, topo, w, nodes, candidates, edits[i], options, kept);
  }
}

}  // namespace plush
