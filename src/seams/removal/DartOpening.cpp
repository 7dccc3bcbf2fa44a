#include "seams/removal/GreedyRemoval.h"

#include "seams/Pieces.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace plush::removal {

// A segment between two pieces that cannot go whole may go in part: the
// part left at one end becomes a dart into the merged piece, where its
// flattening can open a wedge (what a plush designer does at a curved
// spot). Only segments whose whole removal failed on the area alone (as
// the last greedy pass judged it) are tried: a dart of half the segment
// from either end, then of a quarter.
// Returns the number of segments opened.
int GreedyRemoval::openIntoDarts() {
  constexpr double kLongDart = 0.5, kShortDart = 0.25;  // of the segment's edges
  constexpr std::size_t kShortestOpened = 4;  // edges: shorter segments are not worth a dart
  std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  std::stable_sort(segments.begin(), segments.end(),
                   [](const SeamSegment& a, const SeamSegment& b) { return a.cost > b.cost; });
  auto eligible = [&](const SeamSegment& segment) {
    const std::size_t n = segment.edges.size();
    if ((segment.kinds & options.keptKinds) || n < kShortestOpened || segment.vertices.front() == segment.vertices.back())
      return false;
    const TrialRemoval whole = removeForTrial(topo, segment, options.pruneDarts, tracker, kinds);
    const bool overArea = whole.valid && verdicts.failsOnlyOnArea(whole, kinds);
    putBack(whole, kinds);
    return overArea;
  };
  // A dart of `share` of the segment left at its front or back end: the
  // trial, its pieces queued for judging.
  auto dartTrial = [&](const SeamSegment& segment, double share, bool atFront) {
    const std::size_t n = segment.edges.size();
    const std::size_t kept = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(share * n)), 1, n - 1);
    SeamSegment open;
    if (atFront) open.edges.assign(segment.edges.begin() + kept, segment.edges.end());
    else open.edges.assign(segment.edges.begin(), segment.edges.end() - kept);
    TrialRemoval trial = removeForTrial(topo, open, false, tracker, kinds);
    if (trial.valid && trial.pieceIds.size() >= 2) verdicts.request(trial, kinds);
    putBack(trial, kinds);
    return trial;
  };
  auto passes = [&](const TrialRemoval& trial) {
    if (!trial.valid || trial.pieceIds.size() < 2) return false;
    for (auto [e, k] : trial.saved) kinds[e] = 0;
    const bool ok = verdicts.allPass(trial, kinds);
    putBack(trial, kinds);
    return ok;
  };
  int opened = 0;
  for (const SeamSegment& segment : segments) {
    if (outOfWork()) {
      stats.budgetSpent = true;
      break;
    }
    if (!eligible(segment)) continue;
    ++stats.segmentsTried;
    // Half the segment from either end, both judged at once; where one
    // passes, a quarter from that end.
    TrialRemoval front = dartTrial(segment, kLongDart, true), back = dartTrial(segment, kLongDart, false);
    verdicts.compute(stats);
    std::optional<TrialRemoval> best;
    for (TrialRemoval* half : {&front, &back}) {
      if (!passes(*half)) continue;
      TrialRemoval quarter = dartTrial(segment, kShortDart, half == &front);
      verdicts.compute(stats);
      best = passes(quarter) ? std::move(quarter) : std::move(*half);
      break;
    }
    if (!best) continue;
    for (auto [e, k] : best->saved) kinds[e] = 0;
    accept(*best, tracker);
    ++stats.segmentsRemoved;
    ++opened;
  }
  return opened;
}

}  // namespace plush::removal
