#include "parts/MeshUnion.h"

#include "mesh/SurfaceMeshConversion.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <string>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace plush {

TriMesh meshUnion(const std::vector<TriMesh>& components) {
  if (components.empty()) return {};
  SurfaceMesh result = toSurfaceMesh(components.front());
  for (std::size_t k = 1; k < components.size(); ++k) {
    SurfaceMesh next = toSurfaceMesh(components[k]);
    SurfaceMesh out;
    if (!PMP::corefine_and_compute_union(result, next, out))
      throw SolverFailure("mesh union: component " + std::to_string(k) + " could not be added (CGAL corefinement)");
    result = std::move(out);
    result.collect_garbage();
  }
  return fromSurfaceMesh(result);
}

}  // namespace plush
