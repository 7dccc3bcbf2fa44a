// One greedy removal from developable pieces (seed chapter 5.3): segments
// taken away worst first while every piece still passes, then the passes at
// and after the fixed point. Each pass is a member defined in a file of its
// own: DartOpening, BayCutRemoval, SeamMoves, TubeSeamReroute,
// CrumbAbsorption.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"
#include "seams/SeamRemovalOptions.h"
#include "seams/removal/TrialRemoval.h"
#include "seams/removal/VerdictCache.h"

#include <cstdint>
#include <vector>

namespace plush {
struct SourceMesh;
}

namespace plush::removal {

// The removal in the order of removalPriority with `lengthExponent`: its
// seams, pieces, verdicts and figures, kept from step to step (the orders
// run to their fixed points side by side, and the one kept goes on from
// there).
class GreedyRemoval {
 public:
  GreedyRemoval(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                const std::vector<int>& nodes, std::vector<std::uint8_t> startKinds, const SeamRemovalOptions& options,
                const SourceMesh& source, double lengthExponent);

  void setThreads(int threads) {
    options.threads = threads;
    verdicts.setThreads(threads);
  }

  /// Greedy passes until none removes a segment; at the fixed point, once,
  /// the dart pass (options.openDarts), and with `moveSeams` the seam moves,
  /// each followed by more passes when it changed anything.
  void toFixedPoint(bool moveSeams);

  /// The passes after the fixed point: reroutes (options.rerouteTubeSeams)
  /// and crumbs.
  void finish();

  std::vector<std::uint8_t> kinds;
  SeamRemovalStats stats;

 private:
  bool outOfWork() const;

  // The passes, each in its own file.
  int openIntoDarts();
  bool removeWithBayCut(const std::vector<double>& lengths, double meshDiagonal, TrialRemoval& trial);
  int moveSeamsToShorterCuts();
  int rerouteSelfSeams();
  void absorbCrumbs();

  const TriMesh& mesh;
  const MeshTopology& topo;
  const std::vector<double>& w;
  const std::vector<int>& nodes;
  SeamRemovalOptions options;
  double lengthExponent;
  VerdictCache verdicts;
  PieceTracker tracker;
  bool dartPassDone = false;
  bool atFixedPoint = false;  // toFixedPoint ran (and finish may have run since)
};

}  // namespace plush::removal
