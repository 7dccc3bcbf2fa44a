#include "seams/removal/GreedyRemoval.h"

#include "flatten/BoundaryFirstFlattening.h"
#include "mesh/Normalize.h"
#include "seams/Pieces.h"

#include <algorithm>
#include <cmath>

namespace plush::removal {
namespace {

// The greedy removal's order: worst first, by the segment's mean W (how
// badly it is placed) times its length to the power 1.5, so a long badly
// placed seam goes before a short one. By mean W alone (the seed's "least
// important first"), short costly segments went first and the pieces they
// joined then blocked the long ones, so the seams came out longer and in
// more pieces. A higher power shortens them further but can leave a piece
// wider than the fabric; weighing length lets the seams run a little worse
// under W.
// The exponent is SeamRemovalOptions::lengthExponents' (1.5 and 3 by default,
// see there).
double removalPriority(const SeamSegment& segment, double lengthExponent) {
  return segment.cost * std::pow(segment.length, lengthExponent);
}

}  // namespace

GreedyRemoval::GreedyRemoval(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                             const std::vector<int>& nodes, std::vector<std::uint8_t> startKinds,
                             const SeamRemovalOptions& options, const SourceMesh& source, double lengthExponent)
    : kinds(std::move(startKinds)),
      mesh(mesh),
      topo(topo),
      w(w),
      nodes(nodes),
      options(options),
      lengthExponent(lengthExponent),
      verdicts(mesh, topo, source, options.maxAreaChange, options.maxMeanDistortion, options.maxPieceWidth,
               options.threads, options.cutBays) {
  stats.lengthExponent = lengthExponent;
  PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
  tracker.facePiece = std::move(pieces.facePiece);
  tracker.faces = std::move(pieces.faces);
}

bool GreedyRemoval::outOfWork() const {
  return (options.stop && options.stop->load()) || stats.facesFlattened > options.workBudgetFaces;
}

void GreedyRemoval::finish() {
  if (options.rerouteTubeSeams && !stats.budgetSpent) stats.seamsRerouted += rerouteSelfSeams();
  if (!stats.budgetSpent) absorbCrumbs();
  verdicts.tallyWidths(stats);
}

void GreedyRemoval::toFixedPoint(bool moveSeams) {
  bool changed = true;
  if (!options.openDarts) dartPassDone = true;
  // For the bay cuts.
  const std::vector<double> lengths = options.cutBays ? edgeLengths(mesh, topo) : std::vector<double>();
  const double meshDiagonal = options.cutBays ? boundingBoxDiagonal(mesh) : 0.0;
  // From a fixed point reached before, the moves come first.
  bool greedyPass = !atFixedPoint;
  while (changed && !stats.budgetSpent) {
    changed = false;
    std::vector<SeamSegment> segments;
    if (greedyPass) {
      ++stats.passes;
      segments = seamSegments(mesh, topo, kinds, w, nodes);
    }
    greedyPass = true;
    std::vector<int> order;
    for (int s = 0; s < static_cast<int>(segments.size()); ++s)
      if (!(segments[s].kinds & options.keptKinds)) order.push_back(s);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) {
                       return removalPriority(segments[a], lengthExponent) > removalPriority(segments[b], lengthExponent);
                     });
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (outOfWork()) {
        stats.budgetSpent = true;
        break;
      }
      ++stats.segmentsTried;
      TrialRemoval trial = removeForTrial(topo, segments[order[i]], options.pruneDarts, tracker, kinds);
      if (!trial.valid) continue;
      if (!verdicts.known(trial, kinds)) {
        // Most trials are refused, so later segments' pieces are judged
        // alongside on the other threads, as if this one stays. Only trials
        // that share no piece with this one or with each other: a removal
        // accepted among them leaves the others' pieces as they were.
        std::vector<int> busy = trial.pieceIds;
        putBack(trial, kinds);
        const int wanted = options.threads > 1 ? kLookahead * options.threads - 1 : 0;
        for (std::size_t ahead = i + 1, taken = 0;
             ahead < order.size() && ahead < i + kLookaheadScan && taken < static_cast<std::size_t>(wanted); ++ahead) {
          const TrialRemoval next = removeForTrial(topo, segments[order[ahead]], options.pruneDarts, tracker, kinds);
          const bool apart = std::none_of(next.pieceIds.begin(), next.pieceIds.end(), [&](int id) {
            return std::find(busy.begin(), busy.end(), id) != busy.end();
          });
          if (next.valid && apart) {
            verdicts.request(next, kinds);
            busy.insert(busy.end(), next.pieceIds.begin(), next.pieceIds.end());
            ++taken;
          }
          putBack(next, kinds);
        }
        // Too few apart to keep the other threads as busy (late in a pass,
        // when few big pieces border every segment, or beside a big piece).
        std::size_t ahead = i + 1;
        queueAsIfRefused(verdicts, options.threads, trial, [&] {
          if (ahead >= order.size() || ahead >= i + kLookaheadScan) return false;
          const TrialRemoval next = removeForTrial(topo, segments[order[ahead++]], options.pruneDarts, tracker, kinds);
          if (next.valid) verdicts.request(next, kinds);
          putBack(next, kinds);
          return true;
        });
        trial = removeForTrial(topo, segments[order[i]], options.pruneDarts, tracker, kinds);
        verdicts.request(trial, kinds);
        verdicts.compute(stats);
      }
      if (verdicts.allPass(trial, kinds)) {
        accept(trial, tracker);
        ++stats.segmentsRemoved;
        changed = true;
      } else if (options.cutBays && verdicts.failsOnlyOnOutline(trial, kinds)) {
        if (removeWithBayCut(lengths, meshDiagonal, trial)) {
          ++stats.segmentsRemoved;
          changed = true;
        }
      } else {
        putBack(trial, kinds);
      }
    }
    // At the fixed point, once: segments that cannot go whole go in part,
    // and the pieces they merge may let more segments go.
    if (!changed && !dartPassDone && !stats.budgetSpent) {
      dartPassDone = true;
      stats.dartsOpened = openIntoDarts();
      changed = stats.dartsOpened > 0;
    }
    // Then seams move to shorter cuts, and the pieces they part may let more
    // segments go; again at the next fixed point, while any moves.
    if (!changed && moveSeams && !stats.budgetSpent) {
      const int moved = moveSeamsToShorterCuts();
      stats.seamsMoved += moved;
      changed = moved > 0;
    }
  }
  atFixedPoint = true;
}

}  // namespace plush::removal
