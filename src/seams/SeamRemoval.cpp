#include "seams/SeamRemoval.h"

#include "fields/Laplacian.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/OverlapCheck.h"
#include "mesh/Errors.h"
#include "seams/ShortestPaths.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>

namespace plush {
namespace {
constexpr double kMaxClosingChange = 0.01;
}  // namespace

PieceVerdict checkPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                        const std::vector<std::uint8_t>& seam, double maxAreaChange) {
  PieceVerdict v;
  const Patch patch = cutPiece(mesh, topo, faces, seam);
  if (!patch.isDisk()) {
    v.reason = "not a disk";
    return v;
  }
  Flattening flat;
  try {
    flat = flattenLengthPreserving(patch.mesh, patch.boundary[0]);
  } catch (const SolverFailure&) {
    v.reason = "flattening failed";
    return v;
  }
  const FlatteningQuality q = measureFlattening(patch.mesh, flat.uv);
  v.areaChange = q.areaChange;
  // The pattern closes all pieces together (one length per seam edge); a
  // piece that needs more than a little change to close on its own would
  // pull its neighbours and may fold then.
  if (flat.maxBoundaryLengthChange > kMaxClosingChange) {
    v.reason = "closing change " + std::to_string(flat.maxBoundaryLengthChange);
    return v;
  }
  if (q.flippedTriangles > 0) {
    v.reason = "flipped triangles";
    return v;
  }
  if (q.areaChange > maxAreaChange || q.meanAreaDistortion > maxAreaChange) {
    v.reason = "area change " + std::to_string(q.areaChange) + ", mean distortion " +
               std::to_string(q.meanAreaDistortion);
    return v;
  }
  std::vector<Eigen::Vector2d> outline;
  for (int b : patch.boundary[0]) outline.push_back(flat.uv[b]);
  if (!isSimplePolygon(outline)) {
    v.reason = "outline not simple";
    return v;
  }
  v.ok = true;
  return v;
}

namespace {

// A cut through `piece` that makes it closer to developable, or empty.
std::vector<int> cutFor(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                        const std::vector<int>& faces, const std::vector<std::uint8_t>& seam) {
  const Patch patch = cutPiece(mesh, topo, faces, seam);
  std::vector<char> allowed(mesh.numVertices(), 0);
  for (int g : patch.globalVertex) allowed[g] = 1;
  if (patch.boundary.empty()) {
    // Closed: a loop through two far vertices. The farthest vertex in hops
    // from the first one is the last one a breadth-first sweep reaches.
    const int start = patch.globalVertex.front();
    int far = start;
    {
      std::vector<int> frontier{start};
      std::vector<char> seen(mesh.numVertices(), 0);
      seen[start] = 1;
      while (!frontier.empty()) {
        std::vector<int> next;
        for (int v : frontier)
          for (int u : topo.vertexNeighbours[v])
            if (allowed[u] && !seen[u]) { seen[u] = 1; next.push_back(u); far = u; }
        frontier.swap(next);
      }
    }
    std::vector<int> cut = shortestPathBetweenSets(topo, w, {start}, {far}, allowed, seam);
    // A slit would be a dart; a second path, disjoint from the first, closes
    // it into a loop that cuts the piece in two.
    std::vector<char> apart = allowed;
    std::vector<std::uint8_t> used = seam;
    for (int e : cut) {
      used[e] = 1;
      for (int v : topo.edges[e])
        if (v != start && v != far) apart[v] = 0;
    }
    const std::vector<int> back = shortestPathBetweenSets(topo, w, {start}, {far}, apart, used);
    if (back.empty()) return {};
    cut.insert(cut.end(), back.begin(), back.end());
    return cut;
  }
  std::vector<int> loopGlobal0;
  for (int b : patch.boundary[0]) loopGlobal0.push_back(patch.globalVertex[b]);
  if (patch.boundary.size() > 1) {
    // A mesh vertex can sit on two loops (as two copies); such a vertex is
    // no way across, so the targets are the other loops' vertices only.
    std::vector<char> onFirst(mesh.numVertices(), 0);
    for (int g : loopGlobal0) onFirst[g] = 1;
    std::vector<int> others;
    for (std::size_t l = 1; l < patch.boundary.size(); ++l)
      for (int b : patch.boundary[l])
        if (!onFirst[patch.globalVertex[b]]) others.push_back(patch.globalVertex[b]);
    return shortestPathBetweenSets(topo, w, loopGlobal0, others, allowed, seam);
  }
  // Across the piece: from a boundary vertex to the one half-way round the
  // loop, through interior vertices only, so the piece falls in two.
  std::vector<char> interior = allowed;
  for (int g : loopGlobal0) interior[g] = 0;
  const int n = static_cast<int>(loopGlobal0.size());
  for (int offset = 0; offset < n; offset += std::max(1, n / 8)) {
    const int a = loopGlobal0[offset], b = loopGlobal0[(offset + n / 2) % n];
    if (a == b) continue;
    std::vector<char> through = interior;
    through[a] = through[b] = 1;
    const std::vector<int> path = shortestPathBetweenSets(topo, w, {a}, {b}, through, seam);
    if (path.size() >= 2) return path;
  }
  // Too small to cross between opposite boundary vertices: cut through the
  // interior vertex with the most curvature instead.
  const Eigen::VectorXd deficit = angleDeficits(patch.mesh);
  int cone = -1;
  double worst = -1.0;
  for (int local = 0; local < patch.mesh.numVertices(); ++local) {
    const int g = patch.globalVertex[local];
    if (interior[g] && std::abs(deficit[local]) > worst) {
      worst = std::abs(deficit[local]);
      cone = g;
    }
  }
  if (cone >= 0) {
    // Through the cone from boundary to boundary, in two disjoint halves, so
    // the piece is cut in two rather than slit.
    std::vector<char> through = interior;
    for (int g : loopGlobal0) through[g] = 1;
    std::vector<int> cut = shortestPathBetweenSets(topo, w, {cone}, loopGlobal0, through, seam);
    std::vector<std::uint8_t> used = seam;
    for (int e : cut) {
      used[e] = 1;
      for (int v : topo.edges[e])
        if (v != cone) through[v] = 0;
    }
    for (int g : loopGlobal0) {
      bool onFirst = false;
      for (int e : cut) onFirst |= topo.edges[e][0] == g || topo.edges[e][1] == g;
      if (!onFirst) through[g] = 1;
    }
    const std::vector<int> other = shortestPathBetweenSets(topo, w, {cone}, loopGlobal0, through, used);
    if (cut.empty() || other.empty()) return {};
    cut.insert(cut.end(), other.begin(), other.end());
    return cut;
  }
  return {};
}

}  // namespace

bool addCutThrough(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                   const std::vector<int>& faces, std::vector<std::uint8_t>& kinds, bool intoTriangles) {
  std::vector<int> cut = intoTriangles ? std::vector<int>() : cutFor(mesh, topo, w, faces, kinds);
  if (cut.empty()) {
    // No path does it (a coarse piece, all of its vertices on seams): cut it
    // into its triangles; the greedy removal joins what it can.
    for (int f : faces)
      for (int e : topo.faceEdges[f])
        if (!kinds[e]) cut.push_back(e);
    if (cut.empty()) return false;
  }
  for (int e : cut) kinds[e] |= kCut;
  return true;
}

int makePiecesDevelopable(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                          std::vector<std::uint8_t>& kinds, const SeamRemovalOptions& options) {
  int cuts = 0;
  const auto start = std::chrono::steady_clock::now();
  auto outOfTime = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.timeLimitSeconds;
  };
  while (cuts < options.maxCuts && !outOfTime()) {
    const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
    bool added = false;
    for (const auto& faces : pieces.faces) {
      if (checkPiece(mesh, topo, faces, kinds, options.maxAreaChange).ok) continue;
      if (!addCutThrough(mesh, topo, w, faces, kinds)) continue;
      ++cuts;
      added = true;
    }
    if (!added) break;
  }
  // Out of cuts: what still fails falls into its triangles, so the removal
  // always starts from developable pieces.
  const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
  for (const auto& faces : pieces.faces)
    if (!checkPiece(mesh, topo, faces, kinds, options.maxAreaChange).ok &&
        addCutThrough(mesh, topo, w, faces, kinds, true))
      ++cuts;
  return cuts;
}

namespace {

// A piece is its faces plus the seam edges inside it (darts and slits); the
// same piece comes up again and again across passes, so verdicts are kept.
std::uint64_t pieceKey(const MeshTopology& topo, const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) { h = (h ^ (x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) * 1099511628211ull; };
  for (int f : faces) {
    mix(static_cast<std::uint64_t>(f));
    for (int e : topo.faceEdges[f])
      if (kinds[e]) mix(0x100000000ull + static_cast<std::uint64_t>(e));
  }
  return h;
}

}  // namespace

SeamRemovalStats removeSeamsGreedily(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds,
                                     const SeamRemovalOptions& options) {
  SeamRemovalStats stats;
  std::unordered_map<std::uint64_t, bool> verdicts;
  if (options.pruneDarts) pruneDanglingSeams(topo, kinds);
  stats.cutsAdded = makePiecesDevelopable(mesh, topo, w, kinds, options);
  const auto start = std::chrono::steady_clock::now();
  auto outOfTime = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.timeLimitSeconds;
  };
  bool changed = true;
  while (changed && !stats.timedOut) {
    changed = false;
    ++stats.passes;
    std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
    std::vector<int> order(segments.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return segments[a].cost > segments[b].cost; });
    for (int s : order) {
      if (outOfTime()) {
        stats.timedOut = true;
        break;
      }
      const SeamSegment& segment = segments[s];
      if (segment.kinds & kTexture) continue;
      ++stats.segmentsTried;
      // Remove the segment, then every seam chain left dangling by it: a
      // removal merges pieces and leaves no dart behind.
      std::vector<std::pair<int, std::uint8_t>> saved;
      bool skip = false;
      for (int e : segment.edges) {
        if (!kinds[e]) { skip = true; break; }  // already gone with an earlier dangling chain
        saved.push_back({e, kinds[e]});
        kinds[e] = 0;
      }
      if (skip) {
        for (auto [e, k] : saved) kinds[e] = k;
        continue;
      }
      if (options.pruneDarts) {
        std::vector<int> ends;
        for (int e : segment.edges)
          for (int v : topo.edges[e]) ends.push_back(v);
        pruneDanglingSeams(topo, kinds, ends, &saved);
      }
      const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
      std::set<int> touched;
      for (auto [e, k] : saved)
        for (int f : topo.edgeFaces[e]) touched.insert(pieces.facePiece[f]);
      bool ok = true;
      for (int p : touched) {
        const std::uint64_t key = pieceKey(topo, pieces.faces[p], kinds);
        auto it = verdicts.find(key);
        if (it == verdicts.end()) {
          ++stats.pieceChecks;
          it = verdicts.emplace(key, checkPiece(mesh, topo, pieces.faces[p], kinds, options.maxAreaChange).ok).first;
        }
        if (!it->second) {
          ok = false;
          break;
        }
      }
      if (ok) {
        ++stats.segmentsRemoved;
        changed = true;
      } else {
        for (auto [e, k] : saved) kinds[e] = k;
      }
    }
  }
  return stats;
}

}  // namespace plush
