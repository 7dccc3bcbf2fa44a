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

struct LabelledUnion {
  TriMesh mesh;
  std::vector<int> faceComponent;  // per triangle: the component whose surface it lies on
  // Per triangle: the faceLabel of the nearest face of that component (0
  // where the component has no labels).
  std::vector<int> faceLabel;
};

/// The union with, per face, the component it came from (the nearest
/// component surface, CGAL AABB trees). With `edgeLength` > 0 the union is
/// then remeshed isotropically to it, each component's region on its own
/// (a face patch map), so the intersection curves stay where they are.
LabelledUnion labelledUnion(const std::vector<TriMesh>& components, double edgeLength);

}  // namespace plush
