// TriMesh <-> CGAL::Surface_mesh. Include only from the few .cpp files that use CGAL.
#pragma once

#include "mesh/TriMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "mesh/Errors.h"

namespace plush {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Vertex i becomes Vertex_index(i) and face f Face_index(f). Throws
/// SolverFailure when CGAL refuses a face (the mesh was not oriented manifold).
inline SurfaceMesh toSurfaceMesh(const TriMesh& mesh) {
  SurfaceMesh sm;
  sm.reserve(mesh.numVertices(), mesh.numTriangles() * 3 / 2, mesh.numTriangles());
  for (const auto& p : mesh.positions) sm.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z()));
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    const auto added = sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                                   SurfaceMesh::Vertex_index(t[2]));
    if (added == SurfaceMesh::null_face())
      throw SolverFailure("face " + std::to_string(f) + " cannot be added to a manifold surface mesh");
  }
  return sm;
}

/// Precondition: no garbage (call collect_garbage() first) and triangles only.
inline TriMesh fromSurfaceMesh(const SurfaceMesh& sm) {
  TriMesh mesh;
  mesh.positions.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
  }
  mesh.triangles.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) t[k] = static_cast<int>(v.idx());
      ++k;
    }
    if (k != 3) throw SolverFailure("surface mesh face " + std::to_string(f.idx()) + " is not a triangle");
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace plush
