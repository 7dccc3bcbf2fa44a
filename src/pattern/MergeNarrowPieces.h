// Narrow pieces merged: a piece nowhere wide enough to sew and turn (see
// pattern/NarrowPieces) is joined to the neighbour it shares the most seam
// with, by taking that seam away, rather than shipped as a sliver. The
// pattern stage flattens the joined piece again and cuts it where it does
// not lie flat.
#pragma once

#include "mesh/MeshTopology.h"
#include "pattern/Pattern.h"
#include "seams/Pieces.h"

#include <cstdint>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace plush {

/// The pieces of `pattern` nowhere `leastWidth` wide (in the units of its
/// vertices2d), in order.
std::vector<int> narrowPieceIndices(const Pattern& pattern, double leastWidth);

/// The pieces of `pattern` no cutter can cut at any size ("specks"): a 2D
/// area under kSpeckAreaShare of all pieces' area, or a width (2 area /
/// perimeter) under kSpeckWidthShare of that area's square root. Ten times
/// the bounds at which check_pattern refuses a piece as zero-area or a needle.
constexpr double kSpeckAreaShare = 1e-6, kSpeckWidthShare = 2e-3;
std::vector<int> speckPieceIndices(const Pattern& pattern);

/// A join of two pieces, each by its smallest face: the narrow one and its neighbour.
using NarrowJoin = std::pair<int, int>;

/// Joins the first of the pieces `narrow` (narrowPieceIndices of the pattern
/// assembled from `pieces`, same order, on `mesh`) whose smallest face is not
/// `skipped` to the neighbour
/// it shares the longest seam with and still makes a disk with, by clearing
/// that seam in `kinds`, unless that join is `refused`. Seam edges in
/// `fixed` (per edge; may be empty) and texture seams stay. Returns the
/// join made, or none.
std::optional<NarrowJoin> mergeNarrowPiece(const std::vector<int>& narrow, const PieceSet& pieces, const TriMesh& mesh,
                                           const MeshTopology& topo, const std::vector<char>& fixed,
                                           const std::vector<char>& skipped, const std::set<NarrowJoin>& refused,
                                           std::vector<std::uint8_t>& kinds);

}  // namespace plush
