// Greedy seam removal (seed chapter 5.3): starting from the candidates, take
// segments away, worst (highest cost) first, keeping a removal only when
// every piece it touches is still a disk that flattens with area change
// <= h, no flipped triangle and a simple outline. The removal's parts live
// in seams/removal/ (trials, the verdict cache, the greedy passes and the
// passes after the fixed point); this header is what the rest calls.
#pragma once

#include "seams/DevelopableCuts.h"
#include "seams/PieceCheck.h"
#include "seams/Pieces.h"
#include "seams/SeamGraph.h"
#include "seams/SeamRemovalOptions.h"

#include <cstdint>
#include <vector>

namespace plush {

/// Runs makePiecesDevelopable, then the greedy removal to a fixed point
/// (once per options.lengthExponents, keeping the shortest seams; then, with
/// options.moveSeams, seams moved to shorter cuts and more passes);
/// then, with options.rerouteTubeSeams, a long seam that opens a tube of its
/// piece moves to a path between the tube's loops that costs less under W,
/// where the piece still passes.
/// Segments with kinds in options.keptKinds (texture seams) are never
/// removed. `nodes`: vertices that always end
/// segments (the extreme points). Deterministic.
SeamRemovalStats removeSeamsGreedily(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<int>& nodes, std::vector<std::uint8_t>& edgeKinds,
                                     const SeamRemovalOptions& options = {});

}  // namespace plush
