#include "mesh/MeshRepair.h"

#include "mesh/SurfaceMeshConversion.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <iterator>
#include <tuple>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace plush {

namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
struct BudgetSpent {};
constexpr std::ptrdiff_t kCutoff = 2000;  // as PMP::self_intersections

// CGAL's test of two faces of a mesh (PMP::internal::do_faces_intersect) on
// triangles given by their vertex ids: faces that share an edge intersect
// only when they fold onto each other, faces that share a vertex when an
// opposite edge meets the other face. Needs no Surface_mesh, whose add_face
// takes time linear in the valence of its corners.
bool facesIntersect(const std::vector<Kernel::Point_3>& p, const std::array<int, 3>& a,
                    const std::array<int, 3>& b) {
  int shared = 0, ia = -1, ib = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, ia = i, ib = j;
  if (shared >= 2) {
    // The corners opposite the shared edge, and the edge's ends.
    int ca = 0, cb = 0;
    while (a[ca] == b[0] || a[ca] == b[1] || a[ca] == b[2]) ++ca;
    while (b[cb] == a[0] || b[cb] == a[1] || b[cb] == a[2]) ++cb;
    const Kernel::Point_3& e0 = p[a[(ca + 1) % 3]];
    const Kernel::Point_3& e1 = p[a[(ca + 2) % 3]];
    return CGAL::coplanar(e0, e1, p[a[ca]], p[b[cb]]) &&
           CGAL::coplanar_orientation(e0, e1, p[a[ca]], p[b[cb]]) == CGAL::POSITIVE;
  }
  const Kernel::Triangle_3 ta(p[a[0]], p[a[1]], p[a[2]]), tb(p[b[0]], p[b[1]], p[b[2]]);
  if (shared == 1)
    return CGAL::do_intersect(ta, Kernel::Segment_3(p[b[(ib + 1) % 3]], p[b[(ib + 2) % 3]])) ||
           CGAL::do_intersect(tb, Kernel::Segment_3(p[a[(ia + 1) % 3]], p[a[(ia + 2) % 3]]));
  return CGAL::do_intersect(ta, tb);
}

}  // namespace

long long selfIntersectionBudget(int faces) {
  // Of the 138 sample meshes, most have 5 to 10 box pairs per face (the faces
  // around their corners), the most (pinion.off, fans of long faces) 27. At
  // about half a microsecond a pair, this bounds the test to some 20 us a face.
  return 40 * static_cast<long long>(faces) + 1000000;
}

SelfIntersection findSelfIntersections(const TriMesh& mesh, long long maxBoxPairs) {
  if (maxBoxPairs < 0) maxBoxPairs = selfIntersectionBudget(mesh.numTriangles());
  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.positions.size());
  for (const auto& q : mesh.positions) points.emplace_back(q.x(), q.y(), q.z());
  SelfIntersection result;
  // The example is the first pair in face order, whatever order the boxes come in.
  auto found = [&](int f, int g) {
    const auto [lo, hi] = std::minmax(f, g);
    if (result.pairs++ == 0 || std::pair(lo, hi) < std::pair(result.exampleA, result.exampleB))
      result.exampleA = lo, result.exampleB = hi;
  };
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangles.size());
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    if (CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]))
      found(f, f);  // as CGAL: a degenerate face gets no box
    else
      boxes.emplace_back(points[t[0]].bbox() + points[t[1]].bbox() + points[t[2]].bbox(), f);
  }
  std::vector<const Box*> pointers;
  pointers.reserve(boxes.size());
  for (const Box& b : boxes) pointers.push_back(&b);
  // First the candidate pairs are counted against the budget, then tested:
  // counting is cheap, testing a fan of a million faces pair by pair is not.
  long long candidates = 0;
  try {
    CGAL::box_self_intersection_d(pointers.begin(), pointers.end(), [&](const Box*, const Box*) {
      if (++candidates > maxBoxPairs) throw BudgetSpent{};
    }, kCutoff);
  } catch (const BudgetSpent&) {
    SelfIntersection gaveUp;
    gaveUp.gaveUp = true;
    gaveUp.boxPairs = maxBoxPairs;
    return gaveUp;
  }
  result.boxPairs = candidates;
  CGAL::box_self_intersection_d(pointers.begin(), pointers.end(), [&](const Box* a, const Box* b) {
    if (facesIntersect(points, mesh.triangles[a->info()], mesh.triangles[b->info()])) found(a->info(), b->info());
  }, kCutoff);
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
