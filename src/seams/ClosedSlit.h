// A slit (a seam that ends inside its piece, both sides on the piece) whose
// two sides lie over each other in the flat: it opens nothing, and the
// piece's outline meets itself there. Sewn up again, the piece is one
// outline without it. Cutting across there instead trims a few faces off
// the piece per round, round after round.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"
#include "seams/Pieces.h"

#include <cstdint>
#include <vector>

namespace plush {

/// `crossing`: where the piece's flat outline first meets itself
/// (findOutlineCrossing with these `kinds`). Where that is on the two
/// sides of one seam edge, the slit's seam edges (from its
/// tip out to where its sides part) are removed from `kinds`, when no kept
/// kind (`keptKinds`) is among them and the piece then lies flat on its own
/// under `maxAreaChange` (its outline may meet itself elsewhere, which the
/// pattern cuts). False, and `kinds` untouched, when there is no such slit.
bool sewUpClosedSlit(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                     const OutlineCrossing& crossing, double maxAreaChange, std::uint8_t keptKinds,
                     std::vector<std::uint8_t>& kinds);

}  // namespace plush
