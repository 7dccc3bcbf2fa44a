// Patch: a set of faces of a mesh as a mesh of its own, with its boundary.
// Pieces of a pattern are patches; flattening works on one patch at a time.
#pragma once

#include "mesh/TriMesh.h"

#include <vector>

namespace plush {

struct Patch {
  TriMesh mesh;                            // local vertices and triangles
  std::vector<int> globalVertex;           // local vertex -> vertex of the source mesh
  std::vector<int> globalFace;             // local triangle -> triangle of the source mesh
  std::vector<std::vector<int>> boundary;  // boundary loops of local vertices, each in
                                           // the order of its triangles (counter-clockwise
                                           // around the patch seen from outside)
  bool pinched = false;                    // a vertex where the boundary touches itself

  /// One boundary loop, no pinch and Euler characteristic 1.
  bool isDisk() const;
  /// V - E + F, with E from the triangles and boundary loops (edge-manifold patches).
  int eulerCharacteristic() const;
};

/// Fills patch.boundary and patch.pinched from patch.mesh's triangles.
void findBoundaryLoops(Patch& patch);

/// Fills patch.boundary from its boundary halfedges, a -> next[a] (-1 where
/// none leaves a), as findBoundaryLoops does once it has found them.
void traceBoundaryLoops(Patch& patch, const std::vector<int>& next);

/// The patch made of `faces` (triangle indices of `mesh`, each once).
/// Precondition: `mesh` is an oriented manifold.
Patch extractPatch(const TriMesh& mesh, const std::vector<int>& faces);

}  // namespace plush
