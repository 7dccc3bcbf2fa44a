#include "mesh/MeshRepair.h"

#include "mesh/SurfaceMeshConversion.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <iterator>
#include <tuple>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace plush {

SelfIntersection findSelfIntersections(const TriMesh& mesh) {
  const SurfaceMesh sm = toSurfaceMesh(mesh);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  SelfIntersection result;
  result.pairs = static_cast<long long>(pairs.size());
  if (!pairs.empty()) {
    result.exampleA = static_cast<int>(pairs.front().first.idx());
    result.exampleB = static_cast<int>(pairs.front().second.idx());
  }
  return result;
}

HoleFillResult fillHoles(TriMesh& mesh) {
  SurfaceMesh sm = toSurfaceMesh(mesh);
  std::vector<SurfaceMesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(sm, std::back_inserter(holes));
  HoleFillResult result;
  result.holes = static_cast<int>(holes.size());
  for (auto h : holes) {
    std::vector<SurfaceMesh::Face_index> newFaces;
    std::vector<SurfaceMesh::Vertex_index> newVertices;
    const bool faired = std::get<0>(PMP::triangulate_refine_and_fair_hole(
        sm, h, std::back_inserter(newFaces), std::back_inserter(newVertices),
        CGAL::parameters::fairing_continuity(1)));
    if (faired) ++result.faired;
  }
  // Hole filling only adds elements, so existing indices are unchanged and the
  // new ones follow them.
  const int oldVertices = mesh.numVertices();
  const int oldTriangles = mesh.numTriangles();
  TriMesh filled = fromSurfaceMesh(sm);
  // Empty source arrays mean "the identity" for the elements that were there.
  auto extended = [](std::vector<int> values, int oldCount, int newCount, int fill, bool identity) {
    if (static_cast<int>(values.size()) != oldCount) {
      values.resize(oldCount);
      for (int i = 0; i < oldCount; ++i) values[i] = identity ? i : 0;
    }
    values.resize(newCount, fill);
    return values;
  };
  filled.sourceVertex = extended(mesh.sourceVertex, oldVertices, filled.numVertices(), -1, true);
  filled.sourceFace = extended(mesh.sourceFace, oldTriangles, filled.numTriangles(), -1, true);
  filled.faceLabel = extended(mesh.faceLabel, oldTriangles, filled.numTriangles(), 0, false);
  result.addedVertices = filled.numVertices() - oldVertices;
  result.addedTriangles = filled.numTriangles() - oldTriangles;
  mesh = std::move(filled);
  return result;
}

void remeshIsotropic(TriMesh& mesh, double targetEdgeLength, int iterations) {
  SurfaceMesh sm = toSurfaceMesh(mesh);
  PMP::isotropic_remeshing(faces(sm), targetEdgeLength, sm,
                           CGAL::parameters::number_of_iterations(iterations));
  sm.collect_garbage();
  mesh = fromSurfaceMesh(sm);
  mesh.sourceFace.assign(mesh.numTriangles(), -1);
  mesh.faceLabel.assign(mesh.numTriangles(), 0);
  mesh.sourceVertex.assign(mesh.numVertices(), -1);
}

}  // namespace plush
