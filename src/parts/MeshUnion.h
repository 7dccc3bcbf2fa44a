// The union of closed meshes (CGAL corefinement): a model made of
// intersecting components becomes one watertight surface.
#pragma once

#include "mesh/TriMesh.h"

#include <vector>

namespace plush {

/// The union of `components` (each closed, manifold, without
/// self-intersections), one after the other. Throws SolverFailure naming the
/// component CGAL could not add.
TriMesh meshUnion(const std::vector<TriMesh>& components);

}  // namespace plush
