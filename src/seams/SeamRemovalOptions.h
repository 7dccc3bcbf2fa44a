// What the greedy seam removal is asked to do (SeamRemovalOptions) and what
// it reports (SeamRemovalStats).
#pragma once

#include "seams/SeamGraph.h"

#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

namespace plush {

/// The final seam smoothing lets a piece's mean area distortion go this much
/// (relative) over max_distortion, h staying as it is; a tiny crumb joining a
/// neighbour at the end of the removal is judged so too.
constexpr double kFinalDistortionSlack = 0.05;

/// SeamRemovalOptions::workBudgetFaces by default.
constexpr std::int64_t kRemovalWorkBudgetFaces = 40'000'000;

struct SeamRemovalOptions {
  double maxAreaChange = 0.05;   // h: |A2D - A3D| / A3D of the whole piece (the seed's test)
  double maxMeanDistortion = 0.175;  // area-weighted mean |a2D / a3D - 1| over the piece's triangles
  int maxCuts = 400;             // cuts added to make the starting pieces developable
  bool pruneDarts = true;        // a removal also takes away the seam chains it leaves dangling
  bool openDarts = false;        // at the fixed point, segments that cannot go whole go in part, leaving darts
  bool cutBays = false;          // a removal whose piece's outline crosses at a bay may go with a shorter cut from the bay (seams/BayCut)
  bool rerouteTubeSeams = false; // at the end, a long seam opening a tube of its piece may move to a path between the tube's loops cheaper under W
  // At the fixed point, a segment between two pieces may go with a shorter
  // cut across their merged piece (of the order kept): shorter seams in
  // fewer pieces, never longer ones, for a little time.
  bool moveSeams = true;
  // The removal stops when its piece checks have flattened this many faces
  // (every piece is still developable then): a budget of work rather than
  // of time, so that the pattern is the same on a slow machine and a fast
  // one. About 35 s of removal on a 118k-vertex teddy on this project's
  // 2-core machines; the samples use a tenth of it.
  std::int64_t workBudgetFaces = kRemovalWorkBudgetFaces;
  const std::atomic<bool>* stop = nullptr;  // set from another thread: stop as when the budget is spent (a Cancel)
  int threads = 2;               // piece checks run ahead on this many threads (same result for any count)
  // The greedy removal takes segments worst first, by mean W times length to
  // the power p, and runs once per p given here, side by side on the
  // threads; the result with the shortest seams is kept. The greedy ends in
  // one of many fixed points, and which depends on the order: neither
  // order alone does better than the other, and the shorter of the two
  // does better than either.
  std::vector<double> lengthExponents = {1.5, 3.0};
  // On meshes with more triangles only the first order runs: there the
  // removal alone keeps both threads busy, so a second one costs as much
  // again for no shorter seams, where on a smaller mesh it costs little.
  int moreOrdersUpToTriangles = 40000;
  // A removal that leaves a piece wider than this (narrowestWidth of its flat
  // outline, mesh units) is refused: the fabric's room across at the sheets'
  // size (fabricRoomAcross), so the pieces fit on the fabric.
  double maxPieceWidth = std::numeric_limits<double>::infinity();
  // Segments with any of these kinds are never removed: texture seams and
  // the user's locks always; part boundaries too when the user wants the
  // parts kept as pieces.
  std::uint8_t keptKinds = kTexture | kLocked | kTemplate;
};

struct SeamRemovalStats {
  int cutsAdded = 0;
  int segmentsTried = 0;
  int segmentsRemoved = 0;
  int passes = 0;
  int pieceChecks = 0;
  int dartsOpened = 0;           // segments taken away in part, the rest left as a dart
  int baysCut = 0;               // segments taken away with a shorter cut from the bay their piece's outline crossed at
  int crumbsAbsorbed = 0;        // tiny pieces merged into a neighbour at the end, leaving darts
  int seamsRerouted = 0;         // seams that opened a tube moved to a cheaper path between its ends' loops
  int seamsMoved = 0;            // segments between two pieces taken away with a shorter cut across the merged piece
  bool budgetSpent = false;      // stopped by workBudgetFaces before the fixed point
  std::int64_t facesFlattened = 0;  // by the piece checks: the work the budget counts
  double lengthExponent = 1.5;   // of the removal order kept (SeamRemovalOptions::lengthExponents)
  int ordersTried = 1;
  // The width bound (SeamRemovalOptions::maxPieceWidth): pieces it refused,
  // and the widest piece that passed. No refusal and a bound at least that
  // wide give the same removal.
  int widthRefusals = 0;
  double widestPassing = 0.0;
};

}  // namespace plush
