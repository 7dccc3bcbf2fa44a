// The cut that lets a piece lie flat whose flat outline crosses itself at a
// bay: an inward notch of the outline whose two sides overlap at its mouth,
// because the surface around it has more angle than the plane can take (a
// saddle at the piece's edge, where most crossings that refuse a merge
// are). Parted from the bay's innermost point across to the far side
// of the outline, each side of the bay turns on its own.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace plush {

/// `outline`: the flat positions of the boundary loop of
/// cutPiece(mesh, topo, faces, kinds), in its order. Returns the cut as mesh
/// edges, the path under the seam cost `w` through the piece's inside from
/// the middle of the bay's loop to the middle half of the rest of the
/// outline; empty when the outline is simple, its first crossing is no
/// bay (a lobe over a neighbour, or both loops turning with the piece), or
/// no such path is there.
std::vector<int> bayCut(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                        const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                        const std::vector<Eigen::Vector2d>& outline);

}  // namespace plush
