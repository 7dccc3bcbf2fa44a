#include "seams/ApplySeamEdits.h"

#include "seams/Pieces.h"
#include "seams/ShortestPaths.h"

#include <algorithm>
#include <cstdio>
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

// The candidate segment nearest `point` that is not all in `seams`, with
// each of its ends that lies off `seams` joined to them along the cheapest
// candidate edges not in `seams`: a segment alone often ends inside a piece
// (its nodes were junctions of candidates that are gone), and a slit with
// two free ends is a hole, not a seam. Empty when no candidate is in reach.
std::vector<int> candidateJoinedToSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                        const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                                        const std::vector<std::uint8_t>& seams, const Eigen::Vector3d& point,
                                        std::uint8_t& kinds) {
  const std::vector<SeamSegment> segments = seamSegments(mesh, topo, candidates, w, nodes);
  const int s = nearestSegment(mesh, segments, point, [&](const SeamSegment& segment) {
    for (int e : segment.edges)
      if (!seams[e]) return true;
    return false;
  });
  if (s < 0) return {};
  const SeamSegment& segment = segments[s];
  kinds = segment.kinds;
  std::vector<char> onSeams(mesh.numVertices(), 0);
  std::vector<int> seamVertices;
  for (int e = 0; e < topo.numEdges(); ++e)
    if (seams[e])
      for (int v : topo.edges[e])
        if (!onSeams[v]) onSeams[v] = 1, seamVertices.push_back(v);
  std::vector<int> edges = segment.edges;
  std::vector<std::uint8_t> unusable(topo.numEdges(), 1);
  for (int e = 0; e < topo.numEdges(); ++e) unusable[e] = !(candidates[e] && !seams[e]);
  for (int e : segment.edges) unusable[e] = 1;
  const std::vector<char> anywhere(mesh.numVertices(), 1);
  for (int end : {segment.vertices.front(), segment.vertices.back()}) {
    if (onSeams[end] || seamVertices.empty()) continue;
    for (int e : shortestPathBetweenSets(topo, w, {end}, seamVertices, anywhere, unusable)) {
      edges.push_back(e);
      unusable[e] = 1;
    }
  }
  return edges;
}

// Cuts avoid a removed seam's edges unless nothing else opens the piece.
constexpr double kRemovedSeamCost = 1e6;

}  // namespace

SeamEditPlan planSeamEdits(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                           const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                           const std::vector<std::uint8_t>& unedited, const std::vector<SeamEdit>& edits,
                           std::uint8_t keptKinds) {
  SeamEditPlan plan;
  plan.kinds = candidates;
  plan.w = w;
  plan.outcomes.resize(edits.size());
  plan.removedEdges.resize(edits.size());
  const std::vector<SeamSegment> seams = seamSegments(mesh, topo, unedited, w, nodes);
  // Last edit wins on an edge: a lock or restore undoes a removal and back.
  std::vector<char> locked(topo.numEdges(), 0), removed(topo.numEdges(), 0);
  for (std::size_t i = 0; i < edits.size(); ++i) {
    const SeamEdit& edit = edits[i];
    SeamEditOutcome& outcome = plan.outcomes[i];
    outcome.edit = edit;
    const std::string where = " near " + pointText(edit.point);
    const Eigen::Vector3d point = toVector(edit.point);
    // Locks and removals mean a seam as the removal leaves it unedited
    // (what the user saw), whole from junction to junction.
    const int s = edit.action == SeamEdit::Action::Restore
                      ? -1
                      : nearestSegment(mesh, seams, point, [](const SeamSegment&) { return true; });
    std::uint8_t kind = s >= 0 ? seams[s].kinds : 0;
    std::vector<int> edges = s >= 0 ? seams[s].edges : std::vector<int>();
    if (edit.action == SeamEdit::Action::Remove) {
      if (s < 0) {
        outcome.message = "no seam" + where;
        continue;
      }
      if (kind & keptKinds) {
        // Before the edits, only centre seams are locked.
        outcome.message = "the " + std::string(kind & kLocked ? "centre" : kindName(kind)) + " seam" + where +
                          " stays (" +
                          (kind & kLocked    ? "centre seams are kept; pattern with centre seams off to remove it"
                           : kind & kTexture ? "texture seams are never removed"
                                             : "part boundaries are kept") +
                          ")";
        continue;
      }
      for (int e : edges) removed[e] = 1, locked[e] = 0;
      plan.removedEdges[i] = edges;
      outcome.applied = true;
      outcome.message = "removed the " + kindName(kind) + " seam" + where + " (" + std::to_string(edges.size()) + " edges)";
      continue;
    }
    // A lock of no seam and a restore take the nearest candidate, joined to the seams.
    const char* what = " seam";
    if (s < 0) {
      edges = candidateJoinedToSeams(mesh, topo, w, nodes, candidates, unedited, point, kind);
      what = " candidate";
    }
    if (edges.empty()) {
      outcome.message = std::string(edit.action == SeamEdit::Action::Lock ? "no seam or candidate seam" : "no removed candidate seam") + where;
      continue;
    }
    for (int e : edges) locked[e] = 1, removed[e] = 0;
    outcome.applied = true;
    outcome.message = std::string(edit.action == SeamEdit::Action::Lock ? "locked the " : "restored the ") + kindName(kind) +
                      what + where + " (" + std::to_string(edges.size()) + " edges; the removal keeps it)";
  }
  for (int e = 0; e < topo.numEdges(); ++e) {
    if (locked[e]) plan.kinds[e] |= kLocked;
    if (removed[e]) plan.kinds[e] = 0, plan.w[e] = kRemovedSeamCost;
  }
  // A removal overridden by a later lock or restore of the same edges is gone.
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (plan.removedEdges[i].empty()) continue;
    bool any = false;
    for (int e : plan.removedEdges[i]) any |= removed[e] != 0;
    if (!any) {
      plan.outcomes[i].applied = false;
      plan.outcomes[i].message += ", then put back by a later edit";
      plan.removedEdges[i].clear();
    }
  }
  return plan;
}

void judgeSeamRemovals(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& unedited,
                       const std::vector<std::uint8_t>& kept, const SeamRemovalOptions& options, SeamEditPlan& plan) {
  for (std::size_t i = 0; i < plan.outcomes.size(); ++i) {
    if (plan.removedEdges[i].empty()) continue;
    int back = 0;
    for (int e : plan.removedEdges[i]) back += kept[e] != 0;
    if (back == 0) continue;
    // Why the pieces need it: the piece the seam's removal makes, as the
    // unedited removal would have had it.
    std::vector<std::uint8_t> without = unedited;
    for (int e : plan.removedEdges[i]) without[e] = 0;
    if (options.pruneDarts) pruneDanglingSeams(topo, without, {}, nullptr);
    const std::string reason = failingPieceReason(mesh, topo, without, plan.removedEdges[i], options);
    SeamEditOutcome& outcome = plan.outcomes[i];
    outcome.applied = false;
    outcome.message = "removing the seam near " + pointText(outcome.edit.point) +
                      " was refused: the pieces there do not lie flat without it" +
                      (reason.empty() ? std::string() : " (" + reason + ")") + "; " + limitText(options) +
                      ", and the removal cut along " + std::to_string(back) + " of its " +
                      std::to_string(plan.removedEdges[i].size()) + " edges again";
  }
}

}  // namespace plush
