#include "seams/removal/GreedyRemoval.h"

#include "mesh/Normalize.h"
#include "seams/PathsAcross.h"
#include "seams/Pieces.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <utility>

namespace plush::removal {
namespace {

// A cut across the merged piece is taken in place of the segment removed
// when it is at most this share of the segment's length.
constexpr double kMovedCutShare = 0.9;

}  // namespace

// At the fixed point, no segment between two pieces can go. Its removal
// with a cut elsewhere across the merged piece may: where the cut is
// shorter than the segment and parts the merged piece into pieces that
// pass, the seam moves there (a neck, a ring round a tube instead of a seam
// along it). Longest segments first; cuts from PathsAcross, cheapest under
// W and shortest (each kind alone finds fewer moves), shortest cut first.
// Every move shortens the seams, so the removal still ends. Returns the
// number of seams moved.
int GreedyRemoval::moveSeamsToShorterCuts() {
  const std::vector<double> lengths = edgeLengths(mesh, topo);
  std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  std::stable_sort(segments.begin(), segments.end(),
                   [](const SeamSegment& a, const SeamSegment& b) { return a.length > b.length; });
  int moved = 0;
  for (const SeamSegment& segment : segments) {
    if (outOfWork()) {
      stats.budgetSpent = true;
      break;
    }
    if ((segment.kinds & options.keptKinds) || segment.vertices.front() == segment.vertices.back()) continue;
    TrialRemoval trial = removeForTrial(topo, segment, options.pruneDarts, tracker, kinds);
    if (!trial.valid || trial.pieceIds.size() < 2) {
      putBack(trial, kinds);
      continue;
    }
    double removed = 0;
    for (auto [e, k] : trial.saved) removed += lengths[e];
    const std::vector<int>& merged = trial.pieces.front();
    const Patch patch = cutPiece(mesh, topo, merged, kinds);
    if (patch.boundary.size() != 1) {
      putBack(trial, kinds);
      continue;
    }
    std::vector<char> allowed(mesh.numVertices(), 0);
    for (int g : patch.globalVertex) allowed[g] = 1;
    std::vector<std::pair<double, std::vector<int>>> cuts;
    for (const std::vector<double>* weights : {&w, &lengths})
      for (std::vector<int>& path : PathsAcross(topo, *weights, patch, allowed, kinds).all(options.threads)) {
        double length = 0;
        for (int e : path) length += lengths[e];
        const bool found = std::any_of(cuts.begin(), cuts.end(), [&](const auto& cut) { return cut.second == path; });
        if (path.size() >= 2 && length <= kMovedCutShare * removed && !found) cuts.push_back({length, std::move(path)});
      }
    std::stable_sort(cuts.begin(), cuts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // Each cut's parts, largest first. The largest parts of all the cuts are
    // judged at once, on the threads: most fail, and then the other parts
    // need no flattening.
    auto setCut = [&](const std::vector<int>& path, bool on) {
      for (int e : path) kinds[e] = on ? kinds[e] | kCut : kinds[e] & static_cast<std::uint8_t>(~kCut);
    };
    auto judged = [](std::vector<std::vector<int>> pieces) {
      TrialRemoval parts;
      parts.valid = true;
      parts.pieces = std::move(pieces);
      return parts;
    };
    std::vector<TrialRemoval> parted(cuts.size());
    parallelFor(static_cast<int>(cuts.size()), options.threads, [&](int c) {
      std::vector<std::uint8_t> withCut = kinds;
      for (int e : cuts[c].second) withCut[e] |= kCut;
      parted[c] = judged(splitPiece(topo, mesh.numTriangles(), merged, withCut));
      std::stable_sort(parted[c].pieces.begin(), parted[c].pieces.end(),
                       [](const auto& a, const auto& b) { return a.size() > b.size(); });
    });
    for (std::size_t c = 0; c < cuts.size(); ++c) {
      if (parted[c].pieces.size() < 2) continue;
      setCut(cuts[c].second, true);
      verdicts.request(judged({parted[c].pieces.front()}), kinds);
      setCut(cuts[c].second, false);
    }
    verdicts.compute(stats);
    bool taken = false;
    for (std::size_t c = 0; c < cuts.size() && !taken; ++c) {
      if (parted[c].pieces.size() < 2) continue;
      setCut(cuts[c].second, true);
      if (verdicts.allPass(judged({parted[c].pieces.front()}), kinds)) {
        verdicts.request(parted[c], kinds);
        verdicts.compute(stats);
        taken = verdicts.allPass(parted[c], kinds);
      }
      if (!taken) {
        setCut(cuts[c].second, false);
        continue;
      }
      acceptParted(trial, parted[c].pieces, tracker);
    }
    if (taken) ++moved;
    else putBack(trial, kinds);
  }
  return moved;
}

}  // namespace plush::removal
