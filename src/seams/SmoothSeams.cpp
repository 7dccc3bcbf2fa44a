#include "seams/SmoothSeams.h"

#include "mesh/Errors.h"
#include "seams/SeamGraph.h"
#include "seams/Pieces.h"
#include "seams/SeamRemoval.h"
#include "seams/SeamStraightening.h"

#include <thread>

namespace plush {
namespace {

// Rounds of giving failing pieces their edge seams back; after the last,
// whatever still fails is left to the pattern's recut.
constexpr int kMaxRounds = 3;

// checkPiece on every piece, spread over `threads`.
std::vector<char> checkPieces(const TriMesh& mesh, const MeshTopology& topo, const PieceSet& pieces,
                              const std::vector<std::uint8_t>& kinds, double maxAreaChange, int threads) {
  std::vector<char> pass(pieces.count(), 0);
  auto work = [&](int first) {
    for (int p = first; p < pieces.count(); p += threads)
      pass[p] = checkPiece(mesh, topo, pieces.faces[p], kinds, maxAreaChange).ok;
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work, t);
  work(0);
  for (auto& h : helpers) h.join();
  return pass;
}

int edgeBetween(const MeshTopology& topo, int a, int b) {
  for (int e : topo.vertexEdges[a])
    if (topo.edges[e][0] == b || topo.edges[e][1] == b) return e;
  return -1;
}

}  // namespace

SmoothedSeamMesh smoothSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                             const std::vector<double>& w, const std::vector<int>& nodes,
                             const SmoothSeamsOptions& smoothing) {
  const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  StraightenOptions options;
  options.keepOnEdges.assign(segments.size(), 0);
  StraightenedSeams straight;
  SmoothedSeamMesh out;
  // Straightening moves piece outlines a little, and the removal accepted
  // some pieces close to h: a piece that no longer passes the piece check
  // gets its own seams back on the edges (where it passed), until all pass.
  for (int round = 0;; ++round) {
    straight = straightenSeams(mesh, topo, segments, options);
    out.mesh = straight.mesh;
    out.topo = buildTopology(out.mesh);
    out.kinds.assign(out.topo.numEdges(), 0);
    std::vector<std::vector<int>> segmentEdges(segments.size());
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const std::vector<int>& path = straight.paths[s];
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const int e = edgeBetween(out.topo, path[k], path[k + 1]);
        if (e < 0) throw SolverFailure("seam smoothing: a straightened seam is not an edge path of the refined mesh");
        out.kinds[e] |= segments[s].kinds;
        segmentEdges[s].push_back(e);
      }
    }
    if (round == 0) out.lengthTaut = straight.lengthAfter;
    if (!smoothing.verifyPieces || round == kMaxRounds) break;
    const PieceSet pieces = findPieces(out.topo, out.mesh.numTriangles(), out.kinds);
    const std::vector<char> pass =
        checkPieces(out.mesh, out.topo, pieces, out.kinds, smoothing.maxAreaChange, std::max(1, smoothing.threads));
    bool reverted = false;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (!straight.straightened[s]) continue;
      bool bordersFailing = false;
      for (int e : segmentEdges[s])
        for (int f : out.topo.edgeFaces[e]) bordersFailing |= !pass[pieces.facePiece[f]];
      if (bordersFailing) options.keepOnEdges[s] = 1, reverted = true;
    }
    if (!reverted) break;
  }
  out.segments = static_cast<int>(segments.size());
  for (bool s : straight.straightened) out.straightened += s ? 1 : 0;
  out.lengthOnEdges = straight.lengthBefore;
  out.lengthShipped = straight.lengthAfter;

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

SmoothedSeamMesh seamsOnEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                              const std::vector<double>& w) {
  SmoothedSeamMesh out;
  out.mesh = mesh;
  out.topo = topo;
  out.kinds = kinds;
  out.w = w;
  for (int e = 0; e < topo.numEdges(); ++e)
    if (kinds[e]) out.lengthOnEdges += (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm();
  out.lengthTaut = out.lengthShipped = out.lengthOnEdges;
  return out;
}

}  // namespace plush
