// Pieces: the face components that the seams separate, and each piece cut
// open along its seams as a patch of its own (vertices on a seam are split,
// one copy per side; the tip of a dart stays one vertex).
#pragma once

#include "flatten/Patch.h"
#include "mesh/MeshTopology.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace plush {

struct PieceSet {
  std::vector<int> facePiece;              // piece id per triangle
  std::vector<std::vector<int>> faces;     // triangles of each piece, ascending
  int count() const { return static_cast<int>(faces.size()); }
};

/// Face components over non-seam edges (`seam[e]` != 0 marks a seam edge).
/// Pieces are numbered in order of their smallest face.
PieceSet findPieces(const MeshTopology& topo, int numFaces, const std::vector<std::uint8_t>& seam);

/// The face components of `faces` (a piece, or part of the mesh) over its
/// non-seam edges, each ascending, in the order of their smallest face.
std::vector<std::vector<int>> splitPiece(const MeshTopology& topo, int numFaces, const std::vector<int>& faces,
                                         const std::vector<std::uint8_t>& seam);

/// 1 for every edge a path inside the piece made of `faces` may not take:
/// seam edges and edges with a face outside the piece; 0 for the rest.
std::vector<std::uint8_t> edgesOffPiece(const MeshTopology& topo, int numFaces, const std::vector<int>& faces,
                                        const std::vector<std::uint8_t>& seam);

/// The piece made of `faces`, cut along every seam edge: two faces share a
/// corner vertex only across a non-seam edge of the piece. The patch's
/// globalVertex maps each copy back to the mesh vertex.
Patch cutPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
               const std::vector<std::uint8_t>& seam);

/// Where a piece's flat outline first meets itself: edges `first` and
/// `second` (firstSelfCrossing) of the boundary loop of `patch`.
struct OutlineCrossing {
  Patch patch;  // cutPiece of the piece, one boundary loop
  int first = -1, second = -1;
};

/// `outline`: the flat positions of the boundary loop of
/// cutPiece(mesh, topo, faces, seam), in its order. None when the outline is
/// simple or is not that piece's one loop.
std::optional<OutlineCrossing> findOutlineCrossing(const TriMesh& mesh, const MeshTopology& topo,
                                                   const std::vector<int>& faces,
                                                   const std::vector<std::uint8_t>& seam,
                                                   const std::vector<Eigen::Vector2d>& outline);

}  // namespace plush
