#include "fields/CurveSkeleton.h"

#include "fields/DeterministicArena.h"
#include "mesh/SurfaceMeshConversion.h"

#include <CGAL/HalfedgeDS_list.h>

// The flow's Polyhedron_3 nodes come from a DeterministicArena: CGAL orders
// them by address (std::set<edge_descriptor> in the edge collapse), and heap
// addresses would make the skeleton depend on the program's history. Only
// the flow's own element types (internal items of this TU) are affected.
namespace std {
template <class Base>
class allocator<CGAL::HalfedgeDS_in_place_list_vertex<Base>>
    : public plush::ArenaAllocator<CGAL::HalfedgeDS_in_place_list_vertex<Base>> {
 public:
  allocator() = default;
  template <class U>
  allocator(const allocator<U>&) {}
};
template <class Base>
class allocator<CGAL::HalfedgeDS_in_place_list_face<Base>>
    : public plush::ArenaAllocator<CGAL::HalfedgeDS_in_place_list_face<Base>> {
 public:
  allocator() = default;
  template <class U>
  allocator(const allocator<U>&) {}
};
template <class Base>
class allocator<std::pair<CGAL::HalfedgeDS_in_place_list_halfedge<Base>, CGAL::HalfedgeDS_in_place_list_halfedge<Base>>>
    : public plush::ArenaAllocator<
          std::pair<CGAL::HalfedgeDS_in_place_list_halfedge<Base>, CGAL::HalfedgeDS_in_place_list_halfedge<Base>>> {
 public:
  allocator() = default;
  template <class U>
  allocator(const allocator<U>&) {}
};
}  // namespace std

#include <CGAL/Random.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <cmath>

namespace plush {
namespace {
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;

// `sm` coarsened to at most `vertices` by collapsing its shortest edges (at
// midpoints, with the flow's own collapse), and the input vertices each
// coarse vertex stands for.
SurfaceMesh coarsenForFlow(const SurfaceMesh& sm, int vertices, std::vector<std::vector<int>>& standsFor) {
  Skeletonization collapse(sm);
  const double diagonal = collapse.min_edge_length() / 0.002;  // the flow's default is 0.002 of it
  double total = 0.0;
  for (auto e : edges(sm)) total += std::sqrt(CGAL::squared_distance(sm.point(source(e, sm)), sm.point(target(e, sm))));
  // Collapsing every edge under a length leaves far fewer vertices than
  // the edges under it (a collapse shortens its neighbours), so the length
  // grows in small steps from half the mean edge.
  double length = 0.5 * total / static_cast<double>(num_edges(sm));
  for (int round = 0; round < 40 && num_vertices(collapse.meso_skeleton()) > std::size_t(vertices); ++round) {
    collapse.set_min_edge_length(std::min(length, 0.05 * diagonal));
    collapse.remesh();
    length *= 1.1;
  }
  SurfaceMesh coarse;
  std::vector<std::pair<Skeletonization::Meso_skeleton::Vertex_const_handle, SurfaceMesh::Vertex_index>> copied;
  CGAL::copy_face_graph(collapse.meso_skeleton(), coarse,
                        CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(copied)));
  standsFor.assign(num_vertices(coarse), {});
  for (const auto& [from, to] : copied)
    for (auto input : from->vertices) standsFor[to.idx()].push_back(static_cast<int>(input.idx()));
  return coarse;
}
}  // namespace

CurveSkeleton computeCurveSkeleton(const TriMesh& mesh, int flowVertices) {
  const SurfaceMesh sm = toSurfaceMesh(mesh);
  Skeletonization::Skeleton skeleton;
  // CGAL draws from its default random generator inside the flow; a fixed
  // seed makes the skeleton a function of the mesh alone.
  CGAL::get_default_random() = CGAL::Random(0);
  // Address space for the flow's mesh elements, far more than they need:
  // pages are committed only as they are used, so reserving costs nothing.
  DeterministicArena arena((std::size_t(256) << 20) + std::size_t(8192) * mesh.numVertices());
  try {
    DeterministicArena::Scope scope(arena);
    if (mesh.numVertices() > flowVertices) {
      std::vector<std::vector<int>> standsFor;
      const SurfaceMesh coarse = coarsenForFlow(sm, flowVertices, standsFor);
      Skeletonization flow(coarse);
      flow(skeleton);
      for (auto node : CGAL::make_range(vertices(skeleton))) {
        std::vector<SurfaceMesh::Vertex_index> inputs;
        for (auto v : skeleton[node].vertices)
          for (int input : standsFor[v.idx()]) inputs.emplace_back(input);
        skeleton[node].vertices = std::move(inputs);
      }
    } else {
      CGAL::extract_mean_curvature_flow_skeleton(sm, skeleton);
    }
  } catch (const std::exception& e) {
    throw SolverFailure(std::string("mean curvature flow skeleton failed: ") + e.what());
  }
  CurveSkeleton out;
  out.vertexNode.assign(mesh.numVertices(), -1);
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    const auto& p = skeleton[v].point;
    const int id = static_cast<int>(out.nodes.size());
    out.nodes.emplace_back(p.x(), p.y(), p.z());
    for (auto mv : skeleton[v].vertices) out.vertexNode[mv.idx()] = id;
  }
  for (auto e : CGAL::make_range(edges(skeleton)))
    out.edges.push_back({static_cast<int>(source(e, skeleton)), static_cast<int>(target(e, skeleton))});
  if (out.nodes.empty()) throw SolverFailure("mean curvature flow skeleton is empty");
  // CGAL's correspondence covers every vertex; should one be missing, the
  // nearest node stands in for it.
  for (int v = 0; v < mesh.numVertices(); ++v) {
    if (out.vertexNode[v] >= 0) continue;
    double best = INFINITY;
    for (int k = 0; k < static_cast<int>(out.nodes.size()); ++k) {
      const double d = (out.nodes[k] - mesh.positions[v]).squaredNorm();
      if (d < best) { best = d; out.vertexNode[v] = k; }
    }
  }
  return out;
}

}  // namespace plush
