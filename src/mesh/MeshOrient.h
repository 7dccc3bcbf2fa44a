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

}  // namespace plush
