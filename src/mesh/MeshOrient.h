// Consistent, outward orientation of a closed or open manifold triangle mesh.
#pragma once

#include "mesh/TriMesh.h"

namespace plush {

/// Flips triangles so that neighbours agree (breadth-first over shared edges),
/// then flips each connected component whose signed volume is negative, so
/// faces point outward (closed components; open ones keep the majority side).
/// Preconditions: edge-manifold (no edge with more than two faces).
/// Returns the number of triangles flipped.
/// Throws InvalidInput when a component is not orientable (a Moebius band).
int orientOutward(TriMesh& mesh, const std::string& sourceName);

/// Turns each triangle's corners (keeping its orientation) so that its
/// least vertex index comes first. Which corner a file lists first would
/// otherwise reach the pattern (edge numbering, sums over corners, ties):
/// a mesh and its inside-out copy, oriented alike, differ only so.
void rotateToLeastCorner(TriMesh& mesh);

}  // namespace plush
