#include "seams/removal/GreedyRemoval.h"

#include "mesh/Normalize.h"
#include "seams/Pieces.h"

#include <algorithm>
#include <map>
#include <utility>

namespace plush::removal {
namespace {

// Pieces this small (of the whole surface) are crumbs no one wants to cut
// out: typically triangles left where a piece had to fall into its triangles.
constexpr double kCrumbArea = 0.01;
// Crumbs this small (a few triangles) may hang on by one edge. Smaller,
// single triangles stay beside a big piece at h already, which can take
// them only as a flap; larger, some patterns come out with longer seams.
constexpr double kTinyCrumbArea = 0.0006;

}  // namespace

// Crumbs get a second chance: a segment around one is removed without taking
// the seam chains it leaves dangling (they stay as darts). The greedy pass
// takes those chains too, and the big neighbour then loses the darts its
// flattening needed.
void GreedyRemoval::absorbCrumbs() {
  std::vector<double> faceArea(mesh.numTriangles());
  double total = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) total += faceArea[f] = triangleArea(mesh, f);
  std::vector<double> pieceArea(tracker.faces.size(), 0.0);
  for (std::size_t p = 0; p < tracker.faces.size(); ++p)
    for (int f : tracker.faces[p]) pieceArea[p] += faceArea[f];
  // Takes a trial that passed: its pieces become one, with their areas summed.
  auto join = [&](TrialRemoval& trial) {
    double merged = 0;
    for (int id : trial.pieceIds) merged += pieceArea[id], pieceArea[id] = 0;
    pieceArea[trial.pieceIds.front()] = merged;
    accept(trial, tracker);
    ++stats.crumbsAbsorbed;
  };
  // Segments stay valid while others go (no chain is pruned here), so one
  // list serves a pass; passes repeat while crumbs merge.
  for (bool changed = true; changed && !stats.budgetSpent;) {
    changed = false;
    const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
    auto bordersCrumb = [&](const SeamSegment& segment) {
      if (segment.kinds & options.keptKinds) return false;
      for (int e : segment.edges)
        for (int f : topo.edgeFaces[e])
          if (pieceArea[tracker.facePiece[f]] < kCrumbArea * total) return true;
      return false;
    };
    // All of this pass's trials are judged at once, on all threads, as if
    // none were taken; a trial that comes after a merge nearby is judged
    // again below when its piece has changed.
    for (const SeamSegment& segment : segments) {
      if (!bordersCrumb(segment)) continue;
      const TrialRemoval trial = removeForTrial(topo, segment, false, tracker, kinds);
      if (trial.valid && trial.pieceIds.size() >= 2) verdicts.request(trial, kinds);
      putBack(trial, kinds);
    }
    verdicts.compute(stats);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (outOfWork()) {
        stats.budgetSpent = true;
        break;
      }
      if (!bordersCrumb(segments[s])) continue;
      TrialRemoval trial = removeForTrial(topo, segments[s], false, tracker, kinds);
      if (!trial.valid) continue;
      ++stats.segmentsTried;
      if (trial.pieceIds.size() < 2) {  // a slit inside one piece: nothing merges
        putBack(trial, kinds);
        continue;
      }
      if (!verdicts.known(trial, kinds)) {
        // A join changed its piece: it is judged again, and the next trials
        // beside it (most around one big piece, one after the other) with it.
        putBack(trial, kinds);
        std::size_t ahead = s + 1;
        queueAsIfRefused(verdicts, options.threads, trial, [&] {
          while (ahead < segments.size() && !bordersCrumb(segments[ahead])) ++ahead;
          if (ahead >= segments.size() || ahead >= s + kLookaheadScan) return false;
          const TrialRemoval next = removeForTrial(topo, segments[ahead++], false, tracker, kinds);
          if (next.valid && next.pieceIds.size() >= 2) verdicts.request(next, kinds);
          putBack(next, kinds);
          return true;
        });
        trial = removeForTrial(topo, segments[s], false, tracker, kinds);
        verdicts.request(trial, kinds);
        verdicts.compute(stats);
      }
      if (verdicts.allPass(trial, kinds)) {
        join(trial);
        ++stats.segmentsRemoved;
        changed = true;
        continue;
      }
      putBack(trial, kinds);
    }
  }
  // A crumb no whole segment can free (a face where three seams meet: each
  // segment around it also parts two big pieces) joins a neighbour across
  // all the edges it shares with it; the rest of those segments stays. A
  // tiny crumb (a few triangles) that no neighbour takes whole is joined across
  // one edge, its other edges left as a dart.
  const std::vector<double> lengths = edgeLengths(mesh, topo);
  VerdictCache slackVerdicts = verdicts.withMeanDistortion(options.maxMeanDistortion * (1.0 + kFinalDistortionSlack));
  for (bool changed = true; changed && !stats.budgetSpent;) {
    changed = false;
    for (std::size_t p = 0; p < tracker.faces.size(); ++p) {
      if (tracker.faces[p].empty() || pieceArea[p] >= kCrumbArea * total) continue;
      if (outOfWork()) {
        stats.budgetSpent = true;
        break;
      }
      // Shared edges per neighbour piece, the longest border first.
      std::map<int, std::vector<int>> shared;
      for (int f : tracker.faces[p])
        for (int e : topo.faceEdges[f]) {
          if (!kinds[e] || (kinds[e] & options.keptKinds)) continue;
          for (int g : topo.edgeFaces[e])
            if (tracker.facePiece[g] != static_cast<int>(p)) shared[tracker.facePiece[g]].push_back(e);
        }
      std::vector<std::pair<double, int>> byBorder;
      for (auto& [neighbour, edges] : shared) {
        double border = 0;
        for (int e : edges) border += lengths[e];
        byBorder.push_back({-border, neighbour});
      }
      std::sort(byBorder.begin(), byBorder.end());
      std::vector<std::vector<int>> borders;
      for (const auto& [negBorder, neighbour] : byBorder) borders.push_back(shared[neighbour]);
      const bool tinyCrumb = pieceArea[p] < kTinyCrumbArea * total;
      if (tinyCrumb)
        for (const auto& [negBorder, neighbour] : byBorder)
          if (shared[neighbour].size() > 1)
            for (int e : shared[neighbour]) borders.push_back({e});
      auto borderTrial = [&](const std::vector<int>& edges) {
        SeamSegment border;
        border.edges = edges;
        return removeForTrial(topo, border, false, tracker, kinds);
      };
      // All of this crumb's joins are judged at once, on all threads; the
      // first that passes, in order, is taken.
      for (const std::vector<int>& edges : borders) {
        const TrialRemoval trial = borderTrial(edges);
        if (trial.valid) verdicts.request(trial, kinds);
        putBack(trial, kinds);
      }
      verdicts.compute(stats);
      // A tiny crumb changes its neighbour's mean distortion by a hair, which
      // may tip one at the bound just over it; the final
      // smoothing allows its slack there anyway. The joins before the first
      // that passes as it is are judged so, at once.
      auto joinsWithSlack = [&](const TrialRemoval& trial) {
        return tinyCrumb && trial.pieces.size() == 1 && slackVerdicts.allPass(trial, kinds);
      };
      if (tinyCrumb) {
        for (const std::vector<int>& edges : borders) {  // up to the first that passes as it is
          const TrialRemoval trial = borderTrial(edges);
          const bool passes = trial.valid && verdicts.allPass(trial, kinds);
          if (trial.valid && !passes && trial.pieces.size() == 1) slackVerdicts.request(trial, kinds);
          putBack(trial, kinds);
          if (passes) break;
        }
        slackVerdicts.compute(stats);
      }
      for (const std::vector<int>& edges : borders) {
        TrialRemoval trial = borderTrial(edges);
        if (!trial.valid) continue;
        const bool joins = verdicts.allPass(trial, kinds) || joinsWithSlack(trial);
        if (!joins) {
          putBack(trial, kinds);
          continue;
        }
        join(trial);
        changed = true;
        break;
      }
    }
  }
}

}  // namespace plush::removal
