#include "seams/SmoothSeams.h"

#include "mesh/Errors.h"
#include "seams/SeamGraph.h"
#include "seams/SeamStraightening.h"

namespace plush {
namespace {

int edgeBetween(const MeshTopology& topo, int a, int b) {
  for (int e : topo.vertexEdges[a])
    if (topo.edges[e][0] == b || topo.edges[e][1] == b) return e;
  return -1;
}

}  // namespace

SmoothedSeamMesh smoothSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                             const std::vector<double>& w, const std::vector<int>& nodes) {
  const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  StraightenedSeams straight = straightenSeams(mesh, topo, segments);
  SmoothedSeamMesh out;
  out.segments = static_cast<int>(segments.size());
  for (bool s : straight.straightened) out.straightened += s ? 1 : 0;
  out.lengthOnEdges = straight.lengthBefore;
  out.lengthSmoothed = straight.lengthAfter;
  out.mesh = std::move(straight.mesh);
  out.topo = buildTopology(out.mesh);

  out.kinds.assign(out.topo.numEdges(), 0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::vector<int>& path = straight.paths[s];
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const int e = edgeBetween(out.topo, path[k], path[k + 1]);
      if (e < 0) throw SolverFailure("seam smoothing: a straightened seam is not an edge path of the refined mesh");
      out.kinds[e] |= segments[s].kinds;
    }
  }

  // W of a refined edge: that of the input edge it is a part of, else the
  // mean over the edges of the input triangle it crosses.
  const int oldVertices = mesh.numVertices();
  // The input edge two refined vertices both lie on, or -1.
  auto commonInputEdge = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    if (b < oldVertices) return edgeBetween(topo, a, b);
    const auto& eb = straight.newVertexEdge[b - oldVertices];
    if (a < oldVertices) return (eb[0] == a || eb[1] == a) ? edgeBetween(topo, eb[0], eb[1]) : -1;
    return straight.newVertexEdge[a - oldVertices] == eb ? edgeBetween(topo, eb[0], eb[1]) : -1;
  };
  out.w.assign(out.topo.numEdges(), 0.0);
  for (int e = 0; e < out.topo.numEdges(); ++e) {
    const int input = commonInputEdge(out.topo.edges[e][0], out.topo.edges[e][1]);
    if (input >= 0) {
      out.w[e] = w[input];
      continue;
    }
    const int parent = straight.parentTriangle[out.topo.edgeFaces[e].front()];
    double sum = 0;
    for (int g : topo.faceEdges[parent]) sum += w[g];
    out.w[e] = sum / 3.0;
  }
  return out;
}

}  // namespace plush
