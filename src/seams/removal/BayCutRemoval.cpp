#include "seams/removal/GreedyRemoval.h"

#include "seams/BayCut.h"
#include "seams/Pieces.h"

namespace plush::removal {
namespace {

// A bay cut is at most this share of the seams its removal takes.
constexpr double kBayCutShare = 0.8;
// No part longer (half its outline's length in 3D) than this many of the
// mesh's bounding-box diagonals: bands cut open around the rings of
// mechanical parts came out several times the toy's size, wider than the
// fabric at the default size.
constexpr double kLongestBayPart = 2.0;

}  // namespace

// A segment whose removal is refused only because the merged piece's
// outline crosses at a bay goes anyway when a cut from the bay (bayCut)
// parts the merged piece into pieces that pass and is at most kBayCutShare
// of what the removal took. The seams get shorter with every such move, so
// the removal still ends. `trial` is applied to `kinds`; true: it was taken
// with the cut, false: it was put back.
bool GreedyRemoval::removeWithBayCut(const std::vector<double>& lengths, double meshDiagonal,
                                     TrialRemoval& trial) {
  double removed = 0;
  for (auto [e, k] : trial.saved) removed += lengths[e];
  const std::vector<Eigen::Vector2d>* outline = verdicts.crossedOutline(trial.pieces.front(), kinds);
  const std::vector<int> path =
      outline ? bayCut(mesh, topo, w, trial.pieces.front(), kinds, *outline) : std::vector<int>();
  double added = 0;
  for (int e : path) added += lengths[e];
  if (path.empty() || added > kBayCutShare * removed) {
    putBack(trial, kinds);
    return false;
  }
  for (int e : path) kinds[e] |= kCut;
  TrialRemoval parted;
  parted.valid = true;
  parted.pieces = splitPiece(topo, mesh.numTriangles(), trial.pieces.front(), kinds);
  bool parts = parted.pieces.size() >= 2;
  for (const auto& part : parted.pieces) {
    double outlineLength = 0;
    for (int f : part)
      for (int e : topo.faceEdges[f])
        if (kinds[e]) outlineLength += lengths[e];
    parts &= outlineLength / 2 <= kLongestBayPart * meshDiagonal;
  }
  if (parts) {
    verdicts.request(parted, kinds);
    verdicts.compute(stats);
  }
  if (!parts || !verdicts.allPass(parted, kinds)) {
    for (int e : path) kinds[e] = 0;
    putBack(trial, kinds);
    return false;
  }
  acceptParted(trial, parted.pieces, tracker);
  ++stats.baysCut;
  return true;
}

}  // namespace plush::removal
