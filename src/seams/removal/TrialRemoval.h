// One segment taken away for a trial, and the pieces the greedy removal
// keeps up to date as trials are taken.
#pragma once

#include "mesh/MeshTopology.h"
#include "seams/SeamGraph.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace plush::removal {

// The pieces during the greedy removal: a removal only ever merges pieces,
// so they are kept up to date by merging lists instead of flood fills.
struct PieceTracker {
  std::vector<int> facePiece;
  std::vector<std::vector<int>> faces;  // ascending; empty once merged away
};

// One segment taken away for a trial: the seam edges it took (with their
// kinds, to put them back) and the one piece around them afterwards.
struct TrialRemoval {
  bool valid = false;  // false: part of the segment was already gone
  std::vector<std::pair<int, std::uint8_t>> saved;
  std::vector<int> pieceIds;            // the pieces it merges
  std::vector<std::vector<int>> pieces;  // the merged piece
  const std::vector<int>* largestMerged = nullptr;  // faces of the largest of them, while the tracker stays
};

/// Takes `segment` away from `kinds` for a trial (with `pruneDarts`, the
/// seam chains it leaves dangling too) and finds the merged piece; invalid
/// when part of the segment was already gone (then `kinds` is as it was).
TrialRemoval removeForTrial(const MeshTopology& topo, const SeamSegment& segment, bool pruneDarts,
                            const PieceTracker& tracker, std::vector<std::uint8_t>& kinds);

/// Takes `trial`: its pieces become one in `tracker`.
void accept(TrialRemoval& trial, PieceTracker& tracker);

/// Takes `trial` with a cut that parts its merged piece into `parts`: the
/// first part keeps the merged piece's id, the others get new ones.
void acceptParted(TrialRemoval& trial, const std::vector<std::vector<int>>& parts, PieceTracker& tracker);

/// Puts the seam edges `trial` took back into `kinds`.
void putBack(const TrialRemoval& trial, std::vector<std::uint8_t>& kinds);

}  // namespace plush::removal
