#include "seams/SmoothSeams.h"

#include "mesh/Errors.h"
#include "seams/Pieces.h"
#include "seams/SeamGraph.h"
#include "seams/SeamRemoval.h"
#include "seams/SeamStraightening.h"
#include "util/ParallelFor.h"

#include <algorithm>

namespace plush {
namespace {

// Rounds of giving failing pieces their edge seams back: in the first ones
// half of a failing piece's straightened seams (those that moved most), in
// the last all of them; whatever still fails is left to the pattern's recut.
constexpr int kMaxRounds = 5;

// checkPiece on every piece, spread over `threads`.
std::vector<char> checkPieces(const TriMesh& mesh, const MeshTopology& topo, const PieceSet& pieces,
                              const std::vector<std::uint8_t>& kinds, double maxAreaChange, double maxMeanDistortion,
                              int threads) {
  std::vector<char> pass(pieces.count(), 0);
  parallelFor(pieces.count(), threads, [&](int p) {
    pass[p] = checkPiece(mesh, topo, pieces.faces[p], kinds, maxAreaChange, maxMeanDistortion).ok;
  });
  return pass;
}

// The seams on one mesh: the mesh, its seam cost and the segments as paths.
struct SeamState {
  TriMesh mesh;
  MeshTopology topo;
  std::vector<double> w;
  std::vector<SeamSegment> segments;  // same order and kinds as the segments smoothed
  double length = 0.0;
  std::vector<bool> moved;            // per segment: straightened in some pass
  int structureLines = 0;             // segments drawn as structure lines in the last pass
};

// One straightening pass: `from`'s segments pulled taut, the mesh refined,
// W carried over (that of the edge a refined edge is part of, else the mean
// over the edges of the triangle it crosses).
SeamState straightenOnce(const SeamState& from, const StraightenOptions& options) {
  StraightenedSeams straight = straightenSeams(from.mesh, from.topo, from.segments, options);
  SeamState to;
  to.mesh = std::move(straight.mesh);
  to.topo = buildTopology(to.mesh);
  to.length = straight.lengthAfter;
  to.moved = from.moved;
  to.segments.resize(from.segments.size());
  for (std::size_t s = 0; s < from.segments.size(); ++s) {
    if (straight.straightened[s]) to.moved[s] = true;
    if (straight.structureLine[s]) ++to.structureLines;
    SeamSegment& segment = to.segments[s];
    segment.kinds = from.segments[s].kinds;
    segment.vertices = straight.paths[s];
    segment.length = straight.segmentLengthAfter[s];
    for (std::size_t k = 0; k + 1 < segment.vertices.size(); ++k) {
      const int e = edgeBetween(to.topo, segment.vertices[k], segment.vertices[k + 1]);
      if (e < 0) throw SolverFailure("seam smoothing: a straightened seam is not an edge path of the refined mesh");
      segment.edges.push_back(e);
    }
  }
  const int oldVertices = from.mesh.numVertices();
  // The edge of `from` two refined vertices both lie on, or -1.
  auto commonEdge = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    if (b < oldVertices) return edgeBetween(from.topo, a, b);
    const auto& eb = straight.newVertexEdge[b - oldVertices];
    if (a < oldVertices) return (eb[0] == a || eb[1] == a) ? edgeBetween(from.topo, eb[0], eb[1]) : -1;
    return straight.newVertexEdge[a - oldVertices] == eb ? edgeBetween(from.topo, eb[0], eb[1]) : -1;
  };
  to.w.assign(to.topo.numEdges(), 0.0);
  for (int e = 0; e < to.topo.numEdges(); ++e) {
    const int old = commonEdge(to.topo.edges[e][0], to.topo.edges[e][1]);
    if (old >= 0) {
      to.w[e] = from.w[old];
      continue;
    }
    const int parent = straight.parentTriangle[to.topo.edgeFaces[e].front()];
    double sum = 0;
    for (int g : from.topo.faceEdges[parent]) sum += from.w[g];
    to.w[e] = sum / 3.0;
  }
  return to;
}

std::vector<std::uint8_t> seamKinds(const SeamState& state) {
  std::vector<std::uint8_t> kinds(state.topo.numEdges(), 0);
  for (const auto& segment : state.segments)
    for (int e : segment.edges) kinds[e] |= segment.kinds;
  return kinds;
}

}  // namespace

SmoothedSeamMesh smoothSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                             const std::vector<double>& w, const std::vector<int>& nodes,
                             const SmoothSeamsOptions& smoothing) {
  SeamState input;
  input.mesh = mesh;
  input.topo = topo;
  input.w = w;
  input.segments = seamSegments(mesh, topo, kinds, w, nodes);
  input.moved.assign(input.segments.size(), false);
  for (const auto& segment : input.segments) input.length += segment.length;

  StraightenOptions options;
  options.keepOnEdges.assign(input.segments.size(), 0);
  if (smoothing.structureLines) options.structureLineKinds = kSegmentation;
  SmoothedSeamMesh out;
  out.segments = static_cast<int>(input.segments.size());
  out.lengthOnEdges = input.length;
  // Straightening moves piece outlines a little, and the removal accepted
  // some pieces close to h: a piece that no longer passes the piece check
  // gets its own seams back on the edges (where it passed), until all pass.
  for (int round = 0;; ++round) {
    // One pass: the corridor is one fan wide, so a staircase whose steps are
    // several edges long keeps some of its corners. Further passes on the
    // refined mesh were tried (up to 4): they did not shorten the shipped
    // seams, because the piece check then gave more of them back.
    SeamState state = straightenOnce(input, options);
    out.kinds = seamKinds(state);
    if (round == 0) out.lengthTaut = state.length;
    out.lengthShipped = state.length;
    out.straightened = 0;
    out.structureLines = state.structureLines;
    for (bool moved : state.moved) out.straightened += moved ? 1 : 0;
    bool reverted = false;
    if (smoothing.verifyPieces && round < kMaxRounds) {
      const PieceSet pieces = findPieces(state.topo, state.mesh.numTriangles(), out.kinds);
      const std::vector<char> pass =
          checkPieces(state.mesh, state.topo, pieces, out.kinds, smoothing.maxAreaChange, smoothing.maxMeanDistortion,
                      std::max(1, smoothing.threads));
      // Per failing piece, its straightened seams, most shortened first.
      std::vector<std::vector<std::pair<double, int>>> moved(pieces.count());
      for (std::size_t s = 0; s < state.segments.size(); ++s) {
        if (!state.moved[s] || options.keepOnEdges[s]) continue;
        std::vector<int> beside;
        for (int e : state.segments[s].edges)
          for (int f : state.topo.edgeFaces[e])
            if (!pass[pieces.facePiece[f]]) beside.push_back(pieces.facePiece[f]);
        std::sort(beside.begin(), beside.end());
        beside.erase(std::unique(beside.begin(), beside.end()), beside.end());
        const double gain = input.segments[s].length - state.segments[s].length;
        for (int p : beside) moved[p].push_back({-gain, static_cast<int>(s)});
      }
      const bool lastCheck = round + 1 == kMaxRounds;
      for (auto& list : moved) {
        std::sort(list.begin(), list.end());
        const std::size_t count = lastCheck ? list.size() : (list.size() + 1) / 2;
        for (std::size_t k = 0; k < count; ++k) options.keepOnEdges[list[k].second] = 1, reverted = true;
      }
    }
    if (!reverted) {
      out.mesh = std::move(state.mesh);
      out.topo = std::move(state.topo);
      out.w = std::move(state.w);
      break;
    }
  }
  return out;
}

SmoothedSeamMesh seamsOnEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                              const std::vector<double>& w, const std::vector<int>& nodes) {
  SmoothedSeamMesh out;
  out.mesh = mesh;
  out.topo = topo;
  out.kinds = kinds;
  out.w = w;
  const std::vector<double> lengths = edgeLengths(mesh, topo);
  for (int e = 0; e < topo.numEdges(); ++e)
    if (kinds[e]) out.lengthOnEdges += lengths[e];
  out.lengthShipped = out.lengthOnEdges;
  out.lengthTaut = straightenSeams(mesh, topo, seamSegments(mesh, topo, kinds, w, nodes)).lengthAfter;
  return out;
}

}  // namespace plush
