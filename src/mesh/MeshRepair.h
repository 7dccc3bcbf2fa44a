// Mesh operations that need CGAL's polygon mesh processing. CGAL stays inside
// MeshRepair.cpp; this header is cheap to include.
#pragma once

#include "mesh/TriMesh.h"

namespace plush {

struct SelfIntersection {
  long long pairs = 0;       // intersecting face pairs (faces sharing an edge or vertex are fine)
  int exampleA = -1, exampleB = -1;
  // Whether the test gave up: more pairs of faces than the budget have
  // overlapping bounding boxes (as the many faces around one vertex do, a
  // polygon of many corners split into a fan), and testing each would take
  // time quadratic in the mesh size. pairs is then 0.
  bool gaveUp = false;
  long long boxPairs = 0;    // pairs of faces whose boxes overlap (when gaveUp: the budget)
};

/// Pairs of faces with overlapping bounding boxes the test goes through
/// before it gives up: linear in the face count, 4 to 8 times what a fine
/// mesh of that size has.
long long selfIntersectionBudget(int faces);

/// Face pairs that intersect other than in their shared vertex or edge; a
/// degenerate (collinear) face counts as a pair with itself. Gives up after
/// `maxBoxPairs` candidate pairs (selfIntersectionBudget by default).
/// Precondition: consistently oriented manifold mesh.
SelfIntersection findSelfIntersections(const TriMesh& mesh, long long maxBoxPairs = -1);

struct HoleFillResult {
  int holes = 0;             // boundary loops found
  int faired = 0;            // of them, filled with a faired patch (the rest: planar-ish fill)
  int addedVertices = 0, addedTriangles = 0;
};

/// Closes every boundary loop with a refined, faired patch
/// (CGAL triangulate_refine_and_fair_hole, C1 continuity). Added triangles get
/// sourceFace -1 and faceLabel 0; added vertices sourceVertex -1.
/// Precondition: consistently oriented manifold mesh; sourceVertex filled.
HoleFillResult fillHoles(TriMesh& mesh);

/// Isotropic remeshing to the given target edge length (CGAL, `iterations`
/// passes). Face and vertex sources are not kept (all -1): for generated shapes.
void remeshIsotropic(TriMesh& mesh, double targetEdgeLength, int iterations = 3);

}  // namespace plush
