#include "seams/SeamRemoval.h"

#include "fields/Laplacian.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/OverlapCheck.h"
#include "flatten/PolygonWidth.h"
#include "mesh/Errors.h"
#include "mesh/Normalize.h"
#include "seams/BayCut.h"
#include "seams/ShortestPaths.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace plush {
namespace {
constexpr double kMaxClosingChange = 0.01;

// What the ARAP steps are judged by: the area-weighted mean distortion and
// the triangles kept at `minAreaRatio` of their area or less.
struct InteriorQuality {
  double meanDistortion = 0.0;
  int folded = 0;
};

// Relaxes the interior of `uv` (ARAP, outline held) when the harmonic one
// folds a triangle or stretches over `maxMeanDistortion`, step by step
// until it passes or a step neither unfolds a triangle nor lowers the mean
// distortion by 1 % (against stopping only on a pass: the triceratops' checks took
// 725 steps instead of 1037, and 3 of 16 patterns tried changed, triceratops
// 11.09 -> 10.76, camel 11.77 -> 11.75, elk 15.74 -> 15.79). A piece over
// 1.5 times the bound without folds is left as it is: on the triceratops,
// the teddy and homer, ARAP brought none of those under it (0 of 38) but
// brought 445 of 575 closer ones under.
// `harmonic`: measureFlattening of `uv` as it comes. True when `uv` moved.
bool relaxWhereItHelps(const FlatteningProblem& problem, const TriMesh& disk, const FlatteningQuality& harmonic,
                       double maxMeanDistortion, double minAreaRatio, std::vector<Eigen::Vector2d>& uv) {
  InteriorQuality last;
  last.meanDistortion = harmonic.meanAreaDistortion;
  last.folded = static_cast<int>(std::count_if(harmonic.triangleAreaRatio.begin(), harmonic.triangleAreaRatio.end(),
                                               [&](double ratio) { return !(ratio > minAreaRatio); }));
  auto passes = [&](const InteriorQuality& q) { return q.folded == 0 && q.meanDistortion <= maxMeanDistortion; };
  if (passes(last) || (last.folded == 0 && last.meanDistortion > 1.5 * maxMeanDistortion)) return false;
  // The same sums as measureFlattening, with the 3D areas made once.
  std::vector<double> area3d(disk.numTriangles());
  for (int f = 0; f < disk.numTriangles(); ++f) area3d[f] = triangleArea(disk, f);
  auto judge = [&](const std::vector<Eigen::Vector2d>& at) {
    InteriorQuality q;
    double total = 0.0;
    for (int f = 0; f < disk.numTriangles(); ++f) {
      const double ratio = area3d[f] > 0 ? flatTriangleArea(at, disk.triangles[f]) / area3d[f] : 0.0;
      if (!(ratio > minAreaRatio)) ++q.folded;
      q.meanDistortion += area3d[f] * std::abs(ratio - 1.0);
      total += area3d[f];
    }
    if (total > 0) q.meanDistortion /= total;
    return q;
  };
  problem.relaxInterior(uv, kArapIterations, [&](const std::vector<Eigen::Vector2d>& at) {
    const InteriorQuality now = judge(at);
    const bool stalled = now.folded >= last.folded && now.meanDistortion > 0.99 * last.meanDistortion;
    last = now;
    return passes(now) || stalled;
  });
  return true;
}

}  // namespace

PieceVerdict checkPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                        const std::vector<std::uint8_t>& seam, double maxAreaChange, double maxMeanDistortion,
                        double minAreaRatio, const SourceMesh* source, const InteriorFactor* inside,
                        bool keepFactor) {
  PieceVerdict v;
  const Patch patch = cutPiece(mesh, topo, faces, seam);
  if (!patch.isDisk()) {
    v.reason = "not a disk";
    return v;
  }
  Flattening flat;
  std::optional<FlatteningProblem> problem;
  try {
    problem.emplace(patch.mesh, patch.boundary[0],
                    CutFrom{source, &patch.globalFace, &patch.globalVertex, inside, keepFactor});
    flat = problem->extend(closeCurve(problem->boundaryLengths(), problem->boundaryTangents()));
  } catch (const SolverFailure&) {
    v.reason = "flattening failed";
    return v;
  }
  FlatteningQuality q = measureFlattening(patch.mesh, flat.uv);
  v.areaChange = q.areaChange;
  // The pattern closes all pieces together (one length per seam edge); a
  // piece that needs more than a little change to close on its own would
  // pull its neighbours and may fold then.
  if (flat.maxBoundaryLengthChange > kMaxClosingChange) {
    v.reason = "closing change " + std::to_string(flat.maxBoundaryLengthChange);
    v.overArea = true;
    return v;
  }
  // The harmonic interior folds or stretches too much: the ARAP interior
  // (what the fabric inside the same outline does) is judged instead. The
  // outline, and so the area change, stay as they are.
  if (q.areaChange <= maxAreaChange && relaxWhereItHelps(*problem, patch.mesh, q, maxMeanDistortion, minAreaRatio, flat.uv))
    q = measureFlattening(patch.mesh, flat.uv);
  // Only a failing piece lists its corners: the removal checks pieces by
  // the thousand and most have no flipped triangle.
  if (q.flippedTriangles > 0 || minAreaRatio > 0)
    for (int t = 0; t < patch.mesh.numTriangles(); ++t)
      if (!(q.triangleAreaRatio[t] > minAreaRatio))
        for (int corner : patch.mesh.triangles[t]) v.flippedCorners.push_back(patch.globalVertex[corner]);
  if (!v.flippedCorners.empty()) {
    v.reason = "flipped triangles";
    return v;
  }
  if (q.areaChange > maxAreaChange || q.meanAreaDistortion > maxMeanDistortion) {
    v.reason = "area change " + std::to_string(q.areaChange) + ", mean distortion " +
               std::to_string(q.meanAreaDistortion);
    v.overArea = true;
    return v;
  }
  std::vector<Eigen::Vector2d> outline;
  for (int b : patch.boundary[0]) outline.push_back(flat.uv[b]);
  if (!isSimplePolygon(outline)) {
    v.reason = "outline not simple";
    v.outlineCrosses = true;
    v.crossedOutline = std::move(outline);
    return v;
  }
  v.ok = true;
  v.width = narrowestWidth(outline);
  if (keepFactor) v.factor = problem->interiorFactor();
  return v;
}

std::vector<PieceVerdict> checkPieces(const TriMesh& mesh, const MeshTopology& topo, const PieceSet& pieces,
                                      const std::vector<std::uint8_t>& seam, double maxAreaChange,
                                      double maxMeanDistortion, double minAreaRatio, int threads,
                                      const SourceMesh* source) {
  std::vector<int> order(pieces.count());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return pieces.faces[a].size() > pieces.faces[b].size(); });
  std::vector<PieceVerdict> verdicts(pieces.count());
  parallelFor(pieces.count(), threads, [&](int k) {
    const int p = order[k];
    verdicts[p] =
        checkPiece(mesh, topo, pieces.faces[p], seam, maxAreaChange, maxMeanDistortion, minAreaRatio, source);
  });
  return verdicts;
}

namespace {

// The share of `faces` in the smaller parts when `path` parts them (0 when
// it does not), by area.
double smallerShare(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                    const std::vector<std::uint8_t>& seam, const std::vector<int>& path) {
  std::vector<std::uint8_t> parted = seam;
  for (int e : path) parted[e] = kCut;
  double total = 0, largest = 0;
  for (const std::vector<int>& part : splitPiece(topo, mesh.numTriangles(), faces, parted)) {
    double area = 0;
    for (int f : part) area += triangleArea(mesh, f);
    total += area;
    largest = std::max(largest, area);
  }
  return total > 0 ? (total - largest) / total : 0.0;
}

// The cheapest path under `w` from the first boundary loop of `patch` to
// another, through vertices `allowed` and on edges not `forbidden`.
std::vector<int> pathJoiningLoops(const MeshTopology& topo, const std::vector<double>& w, const Patch& patch,
                                  const std::vector<char>& allowed, const std::vector<std::uint8_t>& forbidden) {
  std::vector<int> loopGlobal0;
  for (int b : patch.boundary[0]) loopGlobal0.push_back(patch.globalVertex[b]);
  // A mesh vertex can sit on two loops (as two copies); such a vertex is
  // no way across, so the targets are the other loops' vertices only.
  std::vector<char> onFirst(allowed.size(), 0);
  for (int g : loopGlobal0) onFirst[g] = 1;
  std::vector<int> others;
  for (std::size_t l = 1; l < patch.boundary.size(); ++l)
    for (int b : patch.boundary[l])
      if (!onFirst[patch.globalVertex[b]]) others.push_back(patch.globalVertex[b]);
  return shortestPathBetweenSets(topo, w, loopGlobal0, others, allowed, forbidden);
}

// Paths across a disk with one boundary loop: from a boundary vertex to the
// one half-way round the loop, through interior vertices only, so the piece
// falls in two; from 8 vertices about evenly round the loop.
struct PathsAcross {
  std::vector<int> loop;        // the boundary loop's mesh vertices
  std::vector<char> interior;   // the piece's vertices off the loop
  std::vector<int> offsets;     // where on the loop the paths start
  const MeshTopology& topo;
  const std::vector<double>& w;
  const std::vector<std::uint8_t>& seam;

  PathsAcross(const MeshTopology& t, const std::vector<double>& weights, const Patch& patch,
              const std::vector<char>& allowed, const std::vector<std::uint8_t>& seams)
      : interior(allowed), topo(t), w(weights), seam(seams) {
    for (int b : patch.boundary[0]) loop.push_back(patch.globalVertex[b]);
    for (int g : loop) interior[g] = 0;
    const int n = static_cast<int>(loop.size());
    for (int offset = 0; offset < n; offset += std::max(1, n / 8))
      if (loop[offset] != loop[(offset + n / 2) % n]) offsets.push_back(offset);
  }
  std::vector<int> path(std::size_t k) const {
    const int n = static_cast<int>(loop.size());
    const int a = loop[offsets[k]], b = loop[(offsets[k] + n / 2) % n];
    std::vector<char> through = interior;
    through[a] = through[b] = 1;
    return shortestPathBetweenSets(topo, w, {a}, {b}, through, seam);
  }
  // Every path, in offset order (on big pieces each crosses most of the
  // piece, so they are found on all threads).
  std::vector<std::vector<int>> all(int threads) const {
    std::vector<std::vector<int>> paths(offsets.size());
    parallelFor(static_cast<int>(paths.size()), threads, [&](int k) { paths[k] = path(k); });
    return paths;
  }
};

// A cut through `piece` that makes it closer to developable, or empty.
// Across a disk, the first path found between opposite boundary vertices,
// or with `balanced` the one of the 8 tried with the largest smaller part
// per cost under W (see addCutThrough).
std::vector<int> cutFor(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                        const std::vector<int>& faces, const std::vector<std::uint8_t>& seam, bool balanced,
                        int threads) {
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
  if (patch.boundary.size() > 1) return pathJoiningLoops(topo, w, patch, allowed, seam);
  const PathsAcross across(topo, w, patch, allowed, seam);
  const std::vector<char>& interior = across.interior;
  const std::vector<int>& loopGlobal0 = across.loop;
  if (!balanced) {
    for (std::size_t k = 0; k < across.offsets.size(); ++k)
      if (std::vector<int> path = across.path(k); path.size() >= 2) return path;
  } else {
    const std::vector<std::vector<int>> paths = across.all(threads);
    std::vector<double> score(paths.size(), 0.0);
    parallelFor(static_cast<int>(paths.size()), threads, [&](int k) {
      if (paths[k].size() < 2) return;
      double cost = 0;
      for (int e : paths[k]) cost += w[e];
      score[k] = smallerShare(mesh, topo, faces, seam, paths[k]) / std::max(cost, 1e-300);
    });
    const auto best = std::max_element(score.begin(), score.end());  // the first of equals
    if (best != score.end() && *best > 0.0) return paths[best - score.begin()];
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
                   const std::vector<int>& faces, std::vector<std::uint8_t>& kinds, bool intoTriangles, bool balanced,
                   int threads) {
  std::vector<int> cut = intoTriangles ? std::vector<int>() : cutFor(mesh, topo, w, faces, kinds, balanced, threads);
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

bool partsLieFlat(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                  const std::vector<std::uint8_t>& kinds, const std::vector<int>& cut, double maxAreaChange) {
  std::vector<std::uint8_t> parted = kinds;
  for (int e : cut) parted[e] |= kCut;
  for (const std::vector<int>& part : splitPiece(topo, mesh.numTriangles(), faces, parted))
    if (!checkPiece(mesh, topo, part, parted, maxAreaChange, std::numeric_limits<double>::infinity()).ok) return false;
  return true;
}

bool addCutThroughWherePartsPass(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const std::vector<int>& faces, double maxAreaChange, std::vector<std::uint8_t>& kinds,
                                 int threads) {
  const Patch patch = cutPiece(mesh, topo, faces, kinds);
  if (patch.boundary.size() != 1) return false;
  std::vector<char> allowed(mesh.numVertices(), 0);
  for (int g : patch.globalVertex) allowed[g] = 1;
  const std::vector<std::vector<int>> paths = PathsAcross(topo, w, patch, allowed, kinds).all(threads);
  // Judged on all threads; the first in offset order that passes is taken.
  // (A path between two outline vertices through the inside parts a disk.)
  std::vector<char> passes(paths.size(), 0);
  parallelFor(static_cast<int>(paths.size()), threads, [&](int k) {
    passes[k] = paths[k].size() >= 2 && partsLieFlat(mesh, topo, faces, kinds, paths[k], maxAreaChange);
  });
  for (std::size_t k = 0; k < paths.size(); ++k)
    if (passes[k]) {
      for (int e : paths[k]) kinds[e] |= kCut;
      return true;
    }
  return false;
}

bool addCutBetween(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces, int a, int b,
                   std::vector<std::uint8_t>& kinds) {
  if (a == b) return false;
  // On edges inside the piece (both faces in it, no seam): every such edge
  // between two boundary vertices parts the disk, so the path may touch the
  // boundary on its way (a spike of boundary vertices only is crossed so).
  std::vector<char> through(mesh.numVertices(), 0);
  for (int f : faces)
    for (int v : mesh.triangles[f]) through[v] = 1;
  const std::vector<int> path = shortestPathBetweenSets(topo, edgeLengths(mesh, topo), {a}, {b}, through,
                                                        edgesOffPiece(topo, mesh.numTriangles(), faces, kinds));
  if (path.empty()) return false;
  for (int e : path) kinds[e] |= kCut;
  return true;
}

int makePiecesDevelopable(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                          std::vector<std::uint8_t>& kinds, const SeamRemovalOptions& options,
                          const SourceMesh* given) {
  int cuts = 0;
  std::optional<SourceMesh> made;
  if (!given) made = sourceMesh(mesh);
  const SourceMesh& source = given ? *given : *made;
  const auto start = std::chrono::steady_clock::now();
  auto outOfTime = [&] {
    return (options.stop && options.stop->load()) ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.timeLimitSeconds;
  };
  while (cuts < options.maxCuts && !outOfTime()) {
    const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
    // All pieces are judged at once, on all threads. A cut stays inside
    // its piece as a rule, but a path may run along a chord of a
    // neighbour; a piece one touched is judged again when its turn comes.
    const std::vector<PieceVerdict> verdicts = checkPieces(mesh, topo, pieces, kinds, options.maxAreaChange,
                                                           options.maxMeanDistortion, 0.0, options.threads, &source);
    std::vector<char> faceTouched(mesh.numTriangles(), 0);
    bool added = false;
    for (int p = 0; p < pieces.count(); ++p) {
      const auto& faces = pieces.faces[p];
      const bool touched = std::any_of(faces.begin(), faces.end(), [&](int f) { return faceTouched[f] != 0; });
      if (touched ? checkPiece(mesh, topo, faces, kinds, options.maxAreaChange, options.maxMeanDistortion, 0.0,
                               &source).ok
                  : verdicts[p].ok)
        continue;
      const std::vector<std::uint8_t> before = kinds;
      if (!addCutThrough(mesh, topo, w, faces, kinds, false, /*balanced=*/true, options.threads)) continue;
      for (int e = 0; e < topo.numEdges(); ++e)
        if (kinds[e] != before[e])
          for (int f : topo.edgeFaces[e]) faceTouched[f] = 1;
      ++cuts;
      added = true;
    }
    if (!added) break;
  }
  // Out of cuts: what still fails falls into its triangles, so the removal
  // always starts from developable pieces.
  // (Cutting a piece into its triangles touches no other piece.)
  const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
  const std::vector<PieceVerdict> verdicts = checkPieces(mesh, topo, pieces, kinds, options.maxAreaChange,
                                                         options.maxMeanDistortion, 0.0, options.threads, &source);
  for (int p = 0; p < pieces.count(); ++p)
    if (!verdicts[p].ok && addCutThrough(mesh, topo, w, pieces.faces[p], kinds, true)) ++cuts;
  return cuts;
}

namespace {

// A piece is its faces plus the seam edges inside it (darts and slits); the
// same piece comes up again and again across passes, so verdicts are kept.
// The key also takes the seam edges around the piece, unless `innerOnly`
// (then it is the same for every trial that removes a seam around the
// piece; `faces` ascending).
std::uint64_t pieceKey(const MeshTopology& topo, const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                       bool innerOnly = false) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) { h = (h ^ (x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) * 1099511628211ull; };
  auto inner = [&](int e) {
    for (int g : topo.edgeFaces[e])
      if (!std::binary_search(faces.begin(), faces.end(), g)) return false;
    return true;
  };
  for (int f : faces) {
    mix(static_cast<std::uint64_t>(f));
    for (int e : topo.faceEdges[f])
      if (kinds[e] && (!innerOnly || inner(e))) mix(0x100000000ull + static_cast<std::uint64_t>(e));
  }
  return h;
}

}  // namespace

namespace {

// The pieces during the greedy removal: a removal only ever merges pieces,
// so they are kept up to date by merging lists instead of flood fills.
struct PieceTracker {
  std::vector<int> facePiece;
  std::vector<std::vector<int>> faces;  // ascending; empty once merged away
};

// One segment taken away for a trial: the seam edges it took (with their
// kinds, to put them back) and the one piece around them afterwards.
struct TrialRemoval {
  bool valid = false;  // false: part of the segment was already gone
  std::vector<std::pair<int, std::uint8_t>> saved;
  std::vector<int> pieceIds;            // the pieces it merges
  std::vector<std::vector<int>> pieces;  // the merged piece
  const std::vector<int>* largestMerged = nullptr;  // faces of the largest of them, while the tracker stays
};

TrialRemoval removeForTrial(const MeshTopology& topo, const SeamSegment& segment, bool pruneDarts,
                            const PieceTracker& tracker, std::vector<std::uint8_t>& kinds) {
  TrialRemoval trial;
  for (int e : segment.edges) {
    if (!kinds[e]) {  // already gone with an earlier dangling chain
      for (auto [g, k] : trial.saved) kinds[g] = k;
      trial.saved.clear();
      return trial;
    }
    trial.saved.push_back({e, kinds[e]});
    kinds[e] = 0;
  }
  trial.valid = true;
  // Every seam chain left dangling goes too: a removal merges pieces and
  // leaves no dart behind.
  if (pruneDarts) {
    std::vector<int> ends;
    for (int e : segment.edges)
      for (int v : topo.edges[e]) ends.push_back(v);
    pruneDanglingSeams(topo, kinds, ends, &trial.saved);
  }
  // The removed edges join the pieces on their sides into one (the sides
  // of a segment are seam-free fans, and a pruned chain lay inside them).
  for (auto [e, k] : trial.saved)
    for (int f : topo.edgeFaces[e]) trial.pieceIds.push_back(tracker.facePiece[f]);
  std::sort(trial.pieceIds.begin(), trial.pieceIds.end());
  trial.pieceIds.erase(std::unique(trial.pieceIds.begin(), trial.pieceIds.end()), trial.pieceIds.end());
  std::vector<int> merged;
  for (int id : trial.pieceIds) {
    if (trial.pieceIds.size() >= 2 && (!trial.largestMerged || tracker.faces[id].size() > trial.largestMerged->size()))
      trial.largestMerged = &tracker.faces[id];
    std::vector<int> next;
    next.reserve(merged.size() + tracker.faces[id].size());
    std::merge(merged.begin(), merged.end(), tracker.faces[id].begin(), tracker.faces[id].end(),
               std::back_inserter(next));
    merged.swap(next);
  }
  trial.pieces.push_back(std::move(merged));
  return trial;
}

void accept(TrialRemoval& trial, PieceTracker& tracker) {
  const int into = trial.pieceIds.front();
  for (int id : trial.pieceIds)
    if (id != into)
      for (int f : tracker.faces[id]) tracker.facePiece[f] = into;
  for (int id : trial.pieceIds) tracker.faces[id].clear();
  tracker.faces[into] = std::move(trial.pieces.front());
}

// Takes `trial` with a cut that parts its merged piece into `parts`: the
// first part keeps the merged piece's id, the others get new ones.
void acceptParted(TrialRemoval& trial, const std::vector<std::vector<int>>& parts, PieceTracker& tracker) {
  accept(trial, tracker);
  const int into = tracker.facePiece[parts.front().front()];
  tracker.faces[into] = parts.front();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    for (int f : parts[k]) tracker.facePiece[f] = static_cast<int>(tracker.faces.size());
    tracker.faces.push_back(parts[k]);
  }
}

void putBack(const TrialRemoval& trial, std::vector<std::uint8_t>& kinds) {
  for (auto [e, k] : trial.saved) kinds[e] = k;
}

// Verdicts are a pure function of a piece (its faces and inner seam edges),
// so they can be computed ahead, in parallel, and kept by key.
class VerdictCache {
  enum class Outcome : std::uint8_t { Passes, OverArea, Crosses, Refused };

 public:
  /// `keepCrossedOutlines`: keep the flat outline of every piece that fails
  /// only on crossing itself (for the bay cuts).
  VerdictCache(const TriMesh& mesh, const MeshTopology& topo, const SourceMesh& source, double maxAreaChange,
               double maxMeanDistortion, double maxWidth, int threads, bool keepCrossedOutlines)
      : mesh_(mesh),
        topo_(topo),
        maxAreaChange_(maxAreaChange),
        maxMeanDistortion_(maxMeanDistortion),
        maxWidth_(maxWidth),
        widths_(std::make_shared<WidthTally>()),
        threads_(std::max(1, threads)),
        keepCrossedOutlines_(keepCrossedOutlines),
        source_(source) {}

  /// Queues the pieces of `trial` whose verdict is not known yet, as seen
  /// with the seams `kinds`.
  void request(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) {
    for (const auto& piece : trial.pieces) {
      const std::uint64_t key = pieceKey(topo_, piece, kinds);
      if (verdicts_.count(key)) continue;
      bool queued = false;
      for (const auto& task : pending_) queued |= task.key == key;
      if (!queued) {
        pending_.push_back({key, piece, kinds, std::nullopt});
        if (trial.largestMerged && piece.size() >= kInsideFromFaces && trial.largestMerged->size() >= kInsideFromFaces)
          pending_.back().insideKey = pieceKey(topo_, *trial.largestMerged, kinds, true);
      }
    }
  }

  /// Computes the queued verdicts, spread over the threads.
  void compute(int& checks) {
    // Largest pieces first, so that no thread is left with a big one at the end.
    std::stable_sort(pending_.begin(), pending_.end(),
                     [](const Task& a, const Task& b) { return a.faces.size() > b.faces.size(); });
    const std::vector<const InteriorFactor*> inside = insideFactors();
    std::vector<Outcome> outcome(pending_.size(), Outcome::Refused);
    std::vector<std::vector<Eigen::Vector2d>> crossed(pending_.size());
    std::vector<std::shared_ptr<const InteriorFactor>> factors(pending_.size());
    std::vector<double> widths(pending_.size(), 0.0);
    parallelFor(static_cast<int>(pending_.size()), threads_, [&](int i) {
      const bool big = pending_[i].faces.size() >= kInsideFromFaces;
      PieceVerdict v = checkPiece(mesh_, topo_, pending_[i].faces, pending_[i].kinds, maxAreaChange_,
                                  maxMeanDistortion_, 0.0, &source_, inside[i], big);
      crossed[i] = std::move(v.crossedOutline);
      widths[i] = v.ok ? v.width : 0.0;
      factors[i] = std::move(v.factor);
      outcome[i] = v.ok && v.width > maxWidth_ ? Outcome::Refused
                   : v.ok             ? Outcome::Passes
                   : v.overArea       ? Outcome::OverArea
                   : v.outlineCrosses ? Outcome::Crosses
                                      : Outcome::Refused;
    });
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      verdicts_[pending_[i].key] = outcome[i];
      if (widths[i] > maxWidth_) ++widths_->refusals;
      else widths_->widestPassing = std::max(widths_->widestPassing, widths[i]);
      const InteriorFactor* factor = factors[i].get();
      if (factor && factor->ldlt.nonZeros() <= kMostFillGrowth * factor->ownOrderFill * factor->ldlt.size())
        insides_[pieceKey(topo_, pending_[i].faces, pending_[i].kinds, true)] = {std::move(factors[i]), batch_};
      if (keepCrossedOutlines_ && outcome[i] == Outcome::Crosses)
        crossedOutlines_[pending_[i].key] = std::move(crossed[i]);
    }
    checks += static_cast<int>(pending_.size());
    pending_.clear();
  }

  void setThreads(int threads) { threads_ = std::max(1, threads); }

  /// An empty cache for the same mesh that judges with another mean-distortion bound.
  VerdictCache withMeanDistortion(double maxMeanDistortion) const {
    VerdictCache other(mesh_, topo_, source_, maxAreaChange_, maxMeanDistortion, maxWidth_, threads_, false);
    other.widths_ = widths_;  // one tally
    return other;
  }

  /// The width bound's refusals and the widest piece passing, in this cache
  /// and those made from it.
  void tallyWidths(SeamRemovalStats& stats) const {
    stats.widthRefusals = widths_->refusals;
    stats.widestPassing = widths_->widestPassing;
  }

  /// Pieces queued and not computed yet, and their faces.
  std::size_t pending() const { return pending_.size(); }
  std::size_t pendingFaces() const {
    std::size_t faces = 0;
    for (const auto& task : pending_) faces += task.faces.size();
    return faces;
  }

  bool known(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    for (const auto& piece : trial.pieces)
      if (!verdicts_.count(pieceKey(topo_, piece, kinds))) return false;
    return true;
  }

  /// Every piece of `trial` passes (all must have been computed).
  bool allPass(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    for (const auto& piece : trial.pieces)
      if (verdicts_.at(pieceKey(topo_, piece, kinds)) != Outcome::Passes) return false;
    return true;
  }

  /// All pieces of `trial` are known, and those that fail only change their
  /// area too much (or need too much change to close): what a dart eases.
  bool failsOnlyOnArea(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    bool over = false;
    for (const auto& piece : trial.pieces) {
      const auto it = verdicts_.find(pieceKey(topo_, piece, kinds));
      if (it == verdicts_.end() || it->second == Outcome::Refused || it->second == Outcome::Crosses) return false;
      over |= it->second == Outcome::OverArea;
    }
    return over;
  }

  /// The flat outline of a piece judged to cross itself, or null (also
  /// when the cache does not keep them).
  const std::vector<Eigen::Vector2d>* crossedOutline(const std::vector<int>& piece,
                                                     const std::vector<std::uint8_t>& kinds) const {
    const auto it = crossedOutlines_.find(pieceKey(topo_, piece, kinds));
    return it == crossedOutlines_.end() ? nullptr : &it->second;
  }

  /// All pieces of `trial` are known, and those that fail do so only because
  /// their flat outline meets itself.
  bool failsOnlyOnOutline(const TrialRemoval& trial, const std::vector<std::uint8_t>& kinds) const {
    bool crosses = false;
    for (const auto& piece : trial.pieces) {
      const auto it = verdicts_.find(pieceKey(topo_, piece, kinds));
      if (it == verdicts_.end() || (it->second != Outcome::Passes && it->second != Outcome::Crosses)) return false;
      crosses |= it->second == Outcome::Crosses;
    }
    return crosses;
  }

 private:
  // A trial of this many faces or more, whose largest merged piece has as
  // many, starts from that piece's factor: about kOwnOrderingFrom interior
  // vertices, where a piece orders itself.
  static constexpr std::size_t kInsideFromFaces = 2 * kOwnOrderingFrom;
  // A factor filled in to more than this many times InteriorFactor::ownOrderFill
  // is not started from: the next trial orders itself afresh.
  static constexpr double kMostFillGrowth = 2.0;
  // Batches a kept factor waits for its next use. A passing trial taken is
  // started from in the next batch; keeping factors for 4 batches brought the
  // teddy at 118k vertices to 796 MB at peak instead of 671, no faster.
  static constexpr int kBatchesKept = 1;

  struct Task {
    std::uint64_t key;
    std::vector<int> faces;
    std::vector<std::uint8_t> kinds;  // the seams as the trial saw them
    std::optional<std::uint64_t> insideKey;  // of the largest piece it merges (innerOnly), for a big trial
  };

  /// Per pending task, the factor of its inside piece (kept when that piece
  /// passed as a trial) or null. A factor not used for kBatchesKept batches
  /// is dropped: the piece it was made for has changed, or was not taken.
  std::vector<const InteriorFactor*> insideFactors() {
    ++batch_;
    std::vector<const InteriorFactor*> inside(pending_.size(), nullptr);
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (!pending_[i].insideKey) continue;
      const auto it = insides_.find(*pending_[i].insideKey);
      if (it == insides_.end()) continue;
      it->second.usedIn = batch_;
      inside[i] = it->second.factor.get();
    }
    for (auto it = insides_.begin(); it != insides_.end();)
      it = it->second.usedIn + kBatchesKept < batch_ ? insides_.erase(it) : std::next(it);
    return inside;
  }

  struct KeptFactor {
    std::shared_ptr<const InteriorFactor> factor;
    int usedIn = 0;  // batch
  };
  const TriMesh& mesh_;
  const MeshTopology& topo_;
  double maxAreaChange_;
  double maxMeanDistortion_;
  double maxWidth_;
  struct WidthTally {
    int refusals = 0;
    double widestPassing = 0.0;
  };
  std::shared_ptr<WidthTally> widths_;
  int threads_;
  bool keepCrossedOutlines_;
  const SourceMesh& source_;
  std::unordered_map<std::uint64_t, Outcome> verdicts_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> crossedOutlines_;  // of the Crosses verdicts
  std::vector<Task> pending_;
  std::unordered_map<std::uint64_t, KeptFactor> insides_;  // by pieceKey(..., innerOnly)
  int batch_ = 0;
};

// Trials judged ahead per thread in the greedy removal: enough for the
// threads to share out pieces of unequal size, few enough that little is
// judged for nothing when a removal is accepted.
constexpr int kLookahead = 4;
constexpr std::size_t kLookaheadScan = 32;  // segments looked through for them

// Queues later trials, judged as if `trial` (not queued) is refused, while
// the other threads would have less to do than `trial` gives one: most
// trials are refused, and if this one is accepted their verdicts go unused.
// `queueNext` queues the next later trial, or returns false when none is
// left. (Filling up by count alone left the teddy's second thread idle for
// most of each round: a piece of 13k-19k faces beside one or two of 4k-5k.)
void queueAsIfRefused(VerdictCache& verdicts, int threads, const TrialRemoval& trial,
                      const std::function<bool()>& queueNext) {
  std::size_t trialFaces = 0;
  for (const auto& piece : trial.pieces) trialFaces += piece.size();
  const auto otherThreads = static_cast<std::size_t>(std::max(1, threads) - 1);
  while ((verdicts.pending() < otherThreads || verdicts.pendingFaces() < otherThreads * trialFaces) && queueNext()) {
  }
}

// Pieces this small (of the whole surface) are crumbs no one wants to cut
// out: typically triangles left where a piece had to fall into its triangles.
constexpr double kCrumbArea = 0.01;
// Crumbs this small (a few triangles of the teddy's 28k) may hang on by one
// edge. At 0.0002 the hand shipped two single triangles (2.2e-4 and 2.5e-4
// of its area) that its big piece, at h already, took only as a flap; at
// 0.0006 the 85 closed samples ship 40 pieces under 200 mm^2 instead of 49
// and 385 pieces instead of 394 (the hand 6 to 3), the seams summing to 538.2
// against 537.9 (rotor_small 5.48 to 6.01 by another removal path); at
// 0.0015 the triceratops and the hand came out longer (9.01, 6.43).
constexpr double kSpeckArea = 0.0006;

// Crumbs get a second chance: a segment around one is removed without taking
// the seam chains it leaves dangling (they stay as darts). The greedy pass
// takes those chains too, and the big neighbour then loses the darts its
// flattening needed.
void absorbCrumbs(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                  const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds, const SeamRemovalOptions& options,
                  const std::function<bool()>& outOfTime, PieceTracker& tracker, VerdictCache& verdicts,
                  SeamRemovalStats& stats) {
  std::vector<double> faceArea(mesh.numTriangles());
  double total = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) total += faceArea[f] = triangleArea(mesh, f);
  std::vector<double> pieceArea(tracker.faces.size(), 0.0);
  for (std::size_t p = 0; p < tracker.faces.size(); ++p)
    for (int f : tracker.faces[p]) pieceArea[p] += faceArea[f];
  // Takes a trial that passed: its pieces become one, with their areas summed.
  auto join = [&](TrialRemoval& trial) {
    double merged = 0;
    for (int id : trial.pieceIds) merged += pieceArea[id], pieceArea[id] = 0;
    pieceArea[trial.pieceIds.front()] = merged;
    accept(trial, tracker);
    ++stats.crumbsAbsorbed;
  };
  // Segments stay valid while others go (no chain is pruned here), so one
  // list serves a pass; passes repeat while crumbs merge.
  for (bool changed = true; changed && !stats.timedOut;) {
    changed = false;
    const std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
    auto bordersCrumb = [&](const SeamSegment& segment) {
      if (segment.kinds & options.keptKinds) return false;
      for (int e : segment.edges)
        for (int f : topo.edgeFaces[e])
          if (pieceArea[tracker.facePiece[f]] < kCrumbArea * total) return true;
      return false;
    };
    // All of this pass's trials are judged at once, on all threads, as if
    // none were taken; a trial that comes after a merge nearby is judged
    // again below when its piece has changed.
    for (const SeamSegment& segment : segments) {
      if (!bordersCrumb(segment)) continue;
      const TrialRemoval trial = removeForTrial(topo, segment, false, tracker, kinds);
      if (trial.valid && trial.pieceIds.size() >= 2) verdicts.request(trial, kinds);
      putBack(trial, kinds);
    }
    verdicts.compute(stats.pieceChecks);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (outOfTime()) {
        stats.timedOut = true;
        break;
      }
      if (!bordersCrumb(segments[s])) continue;
      TrialRemoval trial = removeForTrial(topo, segments[s], false, tracker, kinds);
      if (!trial.valid) continue;
      ++stats.segmentsTried;
      if (trial.pieceIds.size() < 2) {  // a slit inside one piece: nothing merges
        putBack(trial, kinds);
        continue;
      }
      if (!verdicts.known(trial, kinds)) {
        // A join changed its piece: it is judged again, and the next trials
        // beside it (most around one big piece, one after the other) with it.
        putBack(trial, kinds);
        std::size_t ahead = s + 1;
        queueAsIfRefused(verdicts, options.threads, trial, [&] {
          while (ahead < segments.size() && !bordersCrumb(segments[ahead])) ++ahead;
          if (ahead >= segments.size() || ahead >= s + kLookaheadScan) return false;
          const TrialRemoval next = removeForTrial(topo, segments[ahead++], false, tracker, kinds);
          if (next.valid && next.pieceIds.size() >= 2) verdicts.request(next, kinds);
          putBack(next, kinds);
          return true;
        });
        trial = removeForTrial(topo, segments[s], false, tracker, kinds);
        verdicts.request(trial, kinds);
        verdicts.compute(stats.pieceChecks);
      }
      if (verdicts.allPass(trial, kinds)) {
        join(trial);
        ++stats.segmentsRemoved;
        changed = true;
        continue;
      }
      putBack(trial, kinds);
    }
  }
  // A crumb no whole segment can free (a face where three seams meet: each
  // segment around it also parts two big pieces) joins a neighbour across
  // all the edges it shares with it; the rest of those segments stays. A
  // speck (a few triangles) that no neighbour takes whole is joined across
  // one edge, its other edges left as a dart.
  const std::vector<double> lengths = edgeLengths(mesh, topo);
  VerdictCache slackVerdicts = verdicts.withMeanDistortion(options.maxMeanDistortion * (1.0 + kFinalDistortionSlack));
  for (bool changed = true; changed && !stats.timedOut;) {
    changed = false;
    for (std::size_t p = 0; p < tracker.faces.size(); ++p) {
      if (tracker.faces[p].empty() || pieceArea[p] >= kCrumbArea * total) continue;
      if (outOfTime()) {
        stats.timedOut = true;
        break;
      }
      // Shared edges per neighbour piece, the longest border first.
      std::map<int, std::vector<int>> shared;
      for (int f : tracker.faces[p])
        for (int e : topo.faceEdges[f]) {
          if (!kinds[e] || (kinds[e] & options.keptKinds)) continue;
          for (int g : topo.edgeFaces[e])
            if (tracker.facePiece[g] != static_cast<int>(p)) shared[tracker.facePiece[g]].push_back(e);
        }
      std::vector<std::pair<double, int>> byBorder;
      for (auto& [neighbour, edges] : shared) {
        double border = 0;
        for (int e : edges) border += lengths[e];
        byBorder.push_back({-border, neighbour});
      }
      std::sort(byBorder.begin(), byBorder.end());
      std::vector<std::vector<int>> borders;
      for (const auto& [negBorder, neighbour] : byBorder) borders.push_back(shared[neighbour]);
      const bool speck = pieceArea[p] < kSpeckArea * total;
      if (speck)
        for (const auto& [negBorder, neighbour] : byBorder)
          if (shared[neighbour].size() > 1)
            for (int e : shared[neighbour]) borders.push_back({e});
      auto borderTrial = [&](const std::vector<int>& edges) {
        SeamSegment border;
        border.edges = edges;
        return removeForTrial(topo, border, false, tracker, kinds);
      };
      // All of this crumb's joins are judged at once, on all threads; the
      // first that passes, in order, is taken.
      for (const std::vector<int>& edges : borders) {
        const TrialRemoval trial = borderTrial(edges);
        if (trial.valid) verdicts.request(trial, kinds);
        putBack(trial, kinds);
      }
      verdicts.compute(stats.pieceChecks);
      // A speck changes its neighbour's mean distortion by a hair, which
      // may tip one at the bound over it (homer: 0.100049); the final
      // smoothing allows its slack there anyway. The joins before the first
      // that passes as it is are judged so, at once.
      auto joinsWithSlack = [&](const TrialRemoval& trial) {
        return speck && trial.pieces.size() == 1 && slackVerdicts.allPass(trial, kinds);
      };
      if (speck) {
        for (const std::vector<int>& edges : borders) {  // up to the first that passes as it is
          const TrialRemoval trial = borderTrial(edges);
          const bool passes = trial.valid && verdicts.allPass(trial, kinds);
          if (trial.valid && !passes && trial.pieces.size() == 1) slackVerdicts.request(trial, kinds);
          putBack(trial, kinds);
          if (passes) break;
        }
        slackVerdicts.compute(stats.pieceChecks);
      }
      for (const std::vector<int>& edges : borders) {
        TrialRemoval trial = borderTrial(edges);
        if (!trial.valid) continue;
        const bool joins = verdicts.allPass(trial, kinds) || joinsWithSlack(trial);
        if (!joins) {
          putBack(trial, kinds);
          continue;
        }
        join(trial);
        changed = true;
        break;
      }
    }
  }
}

// The greedy removal's order: worst first, by the segment's mean W (how
// badly it is placed) times its length to the power 1.5, so a long badly
// placed seam goes before a short one. By mean W alone (the seed's "least
// important first"), short costly segments went first and the pieces they
// joined then blocked the long ones: on the 85 closed samples, seam length /
// sqrt(area) summed to 672.7 with 557 pieces (74 under 12); times length
// 622.0 and 620 (77; the cheese 186 pieces), times length^1.5 613.3 and 464
// (78), times length^2 578.5 and 442 without the cheese, which then had a
// piece wider than the fabric (79 of 84). The mean W along the seams rose 2 %.
// The exponent is SeamRemovalOptions::lengthExponents' (1.5 and 3 by default,
// see there).
double removalPriority(const SeamSegment& segment, double lengthExponent) {
  return segment.cost * std::pow(segment.length, lengthExponent);
}

// A segment between two pieces that cannot go whole may go in part: the
// part left at one end becomes a dart into the merged piece, where its
// flattening can open a wedge (what a plush designer does at a curved
// spot). Only segments whose whole removal failed on the area alone (as
// the last greedy pass judged it) are tried: a dart of half the segment
// from either end, then of a quarter.
// Returns the number of segments opened.
int openIntoDarts(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                  const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds, const SeamRemovalOptions& options,
                  const std::function<bool()>& outOfTime, PieceTracker& tracker, VerdictCache& verdicts,
                  SeamRemovalStats& stats) {
  constexpr double kLongDart = 0.5, kShortDart = 0.25;  // of the segment's edges
  constexpr std::size_t kShortestOpened = 4;  // edges: shorter segments are not worth a dart
  std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  std::stable_sort(segments.begin(), segments.end(),
                   [](const SeamSegment& a, const SeamSegment& b) { return a.cost > b.cost; });
  auto eligible = [&](const SeamSegment& segment) {
    const std::size_t n = segment.edges.size();
    if ((segment.kinds & options.keptKinds) || n < kShortestOpened || segment.vertices.front() == segment.vertices.back())
      return false;
    const TrialRemoval whole = removeForTrial(topo, segment, options.pruneDarts, tracker, kinds);
    const bool overArea = whole.valid && verdicts.failsOnlyOnArea(whole, kinds);
    putBack(whole, kinds);
    return overArea;
  };
  // A dart of `share` of the segment left at its front or back end: the
  // trial, its pieces queued for judging.
  auto dartTrial = [&](const SeamSegment& segment, double share, bool atFront) {
    const std::size_t n = segment.edges.size();
    const std::size_t kept = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(share * n)), 1, n - 1);
    SeamSegment open;
    if (atFront) open.edges.assign(segment.edges.begin() + kept, segment.edges.end());
    else open.edges.assign(segment.edges.begin(), segment.edges.end() - kept);
    TrialRemoval trial = removeForTrial(topo, open, false, tracker, kinds);
    if (trial.valid && trial.pieceIds.size() >= 2) verdicts.request(trial, kinds);
    putBack(trial, kinds);
    return trial;
  };
  auto passes = [&](const TrialRemoval& trial) {
    if (!trial.valid || trial.pieceIds.size() < 2) return false;
    for (auto [e, k] : trial.saved) kinds[e] = 0;
    const bool ok = verdicts.allPass(trial, kinds);
    putBack(trial, kinds);
    return ok;
  };
  int opened = 0;
  for (const SeamSegment& segment : segments) {
    if (outOfTime()) {
      stats.timedOut = true;
      break;
    }
    if (!eligible(segment)) continue;
    ++stats.segmentsTried;
    // Half the segment from either end, both judged at once; where one
    // passes, a quarter from that end.
    TrialRemoval front = dartTrial(segment, kLongDart, true), back = dartTrial(segment, kLongDart, false);
    verdicts.compute(stats.pieceChecks);
    std::optional<TrialRemoval> best;
    for (TrialRemoval* half : {&front, &back}) {
      if (!passes(*half)) continue;
      TrialRemoval quarter = dartTrial(segment, kShortDart, half == &front);
      verdicts.compute(stats.pieceChecks);
      best = passes(quarter) ? std::move(quarter) : std::move(*half);
      break;
    }
    if (!best) continue;
    for (auto [e, k] : best->saved) kinds[e] = 0;
    accept(*best, tracker);
    ++stats.segmentsRemoved;
    ++opened;
  }
  return opened;
}

// A bay cut is at most this share of the seams its removal takes.
constexpr double kBayCutShare = 0.8;
// No part longer (half its outline's length in 3D) than this many of the
// mesh's bounding-box diagonals: bands cut open around the rings of
// mechanical parts came out up to 4.3 times the toy's size, wider than the
// fabric (3.7 times by default).
constexpr double kLongestBayPart = 2.0;

// A segment whose removal is refused only because the merged piece's
// outline crosses at a bay goes anyway when a cut from the bay (bayCut)
// parts the merged piece into pieces that pass and is at most kBayCutShare
// of what the removal took. The seams get shorter with every such move, so
// the removal still ends. `trial` is applied to `kinds`; true: it was taken
// with the cut, false: it was put back.
bool removeWithBayCut(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                      const std::vector<double>& lengths, double meshDiagonal, std::vector<std::uint8_t>& kinds,
                      TrialRemoval& trial, PieceTracker& tracker, VerdictCache& verdicts, SeamRemovalStats& stats) {
  double removed = 0;
  for (auto [e, k] : trial.saved) removed += lengths[e];
  const std::vector<Eigen::Vector2d>* outline = verdicts.crossedOutline(trial.pieces.front(), kinds);
  const std::vector<int> path =
      outline ? bayCut(mesh, topo, w, trial.pieces.front(), kinds, *outline) : std::vector<int>();
  double added = 0;
  for (int e : path) added += lengths[e];
  if (path.empty() || added > kBayCutShare * removed) {
    putBack(trial, kinds);
    return false;
  }
  for (int e : path) kinds[e] |= kCut;
  TrialRemoval parted;
  parted.valid = true;
  parted.pieces = splitPiece(topo, mesh.numTriangles(), trial.pieces.front(), kinds);
  bool parts = parted.pieces.size() >= 2;
  for (const auto& part : parted.pieces) {
    double outlineLength = 0;
    for (int f : part)
      for (int e : topo.faceEdges[f])
        if (kinds[e]) outlineLength += lengths[e];
    parts &= outlineLength / 2 <= kLongestBayPart * meshDiagonal;
  }
  if (parts) {
    verdicts.request(parted, kinds);
    verdicts.compute(stats.pieceChecks);
  }
  if (!parts || !verdicts.allPass(parted, kinds)) {
    for (int e : path) kinds[e] = 0;
    putBack(trial, kinds);
    return false;
  }
  acceptParted(trial, parted.pieces, tracker);
  ++stats.baysCut;
  return true;
}

// A cut across the merged piece is taken in place of the segment removed
// when it is at most this share of the segment's length.
constexpr double kMovedCutShare = 0.9;

// At the fixed point, no segment between two pieces can go. Its removal
// with a cut elsewhere across the merged piece may: where the cut is
// shorter than the segment and parts the merged piece into pieces that
// pass, the seam moves there (a neck, a ring round a tube instead of a seam
// along it). Longest segments first; cuts from PathsAcross, cheapest under
// W and shortest (each alone found fewer moves: on the 85 closed samples
// 579.2 and 578.1 summed seam length / sqrt(area), both 574.5, with the
// moves in each removal order), shortest cut first. Every move shortens
// the seams, so the removal still ends. Returns the number of seams moved.
int moveSeamsToShorterCuts(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                           const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds,
                           const SeamRemovalOptions& options, const std::function<bool()>& outOfTime,
                           PieceTracker& tracker, VerdictCache& verdicts, SeamRemovalStats& stats) {
  const std::vector<double> lengths = edgeLengths(mesh, topo);
  std::vector<SeamSegment> segments = seamSegments(mesh, topo, kinds, w, nodes);
  std::stable_sort(segments.begin(), segments.end(),
                   [](const SeamSegment& a, const SeamSegment& b) { return a.length > b.length; });
  int moved = 0;
  for (const SeamSegment& segment : segments) {
    if (outOfTime()) {
      stats.timedOut = true;
      break;
    }
    if ((segment.kinds & options.keptKinds) || segment.vertices.front() == segment.vertices.back()) continue;
    TrialRemoval trial = removeForTrial(topo, segment, options.pruneDarts, tracker, kinds);
    if (!trial.valid || trial.pieceIds.size() < 2) {
      putBack(trial, kinds);
      continue;
    }
    double removed = 0;
    for (auto [e, k] : trial.saved) removed += lengths[e];
    const std::vector<int>& merged = trial.pieces.front();
    const Patch patch = cutPiece(mesh, topo, merged, kinds);
    if (patch.boundary.size() != 1) {
      putBack(trial, kinds);
      continue;
    }
    std::vector<char> allowed(mesh.numVertices(), 0);
    for (int g : patch.globalVertex) allowed[g] = 1;
    std::vector<std::pair<double, std::vector<int>>> cuts;
    for (const std::vector<double>* weights : {&w, &lengths})
      for (std::vector<int>& path : PathsAcross(topo, *weights, patch, allowed, kinds).all(options.threads)) {
        double length = 0;
        for (int e : path) length += lengths[e];
        const bool found = std::any_of(cuts.begin(), cuts.end(), [&](const auto& cut) { return cut.second == path; });
        if (path.size() >= 2 && length <= kMovedCutShare * removed && !found) cuts.push_back({length, std::move(path)});
      }
    std::stable_sort(cuts.begin(), cuts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // Each cut's parts, largest first. The largest parts of all the cuts are
    // judged at once, on the threads: most fail, and then the other parts
    // need no flattening.
    auto setCut = [&](const std::vector<int>& path, bool on) {
      for (int e : path) kinds[e] = on ? kinds[e] | kCut : kinds[e] & static_cast<std::uint8_t>(~kCut);
    };
    auto judged = [](std::vector<std::vector<int>> pieces) {
      TrialRemoval parts;
      parts.valid = true;
      parts.pieces = std::move(pieces);
      return parts;
    };
    std::vector<TrialRemoval> parted(cuts.size());
    parallelFor(static_cast<int>(cuts.size()), options.threads, [&](int c) {
      std::vector<std::uint8_t> withCut = kinds;
      for (int e : cuts[c].second) withCut[e] |= kCut;
      parted[c] = judged(splitPiece(topo, mesh.numTriangles(), merged, withCut));
      std::stable_sort(parted[c].pieces.begin(), parted[c].pieces.end(),
                       [](const auto& a, const auto& b) { return a.size() > b.size(); });
    });
    for (std::size_t c = 0; c < cuts.size(); ++c) {
      if (parted[c].pieces.size() < 2) continue;
      setCut(cuts[c].second, true);
      verdicts.request(judged({parted[c].pieces.front()}), kinds);
      setCut(cuts[c].second, false);
    }
    verdicts.compute(stats.pieceChecks);
    bool taken = false;
    for (std::size_t c = 0; c < cuts.size() && !taken; ++c) {
      if (parted[c].pieces.size() < 2) continue;
      setCut(cuts[c].second, true);
      if (verdicts.allPass(judged({parted[c].pieces.front()}), kinds)) {
        verdicts.request(parted[c], kinds);
        verdicts.compute(stats.pieceChecks);
        taken = verdicts.allPass(parted[c], kinds);
      }
      if (!taken) {
        setCut(cuts[c].second, false);
        continue;
      }
      acceptParted(trial, parted[c].pieces, tracker);
    }
    if (taken) ++moved;
    else putBack(trial, kinds);
  }
  return moved;
}

// Paths from either boundary loop of the two-loop `patch` (the piece made
// of `faces`) to the other, cheapest under `w` from each of a few evenly
// spaced vertices of the loop, each costing less than `most`; cheapest
// first, no two alike. Several starts give several ways to open the tube:
// the one cheapest path between the loops runs where they come closest,
// which may open it without easing it enough.
std::vector<std::vector<int>> pathsBetweenLoops(const TriMesh& mesh, const MeshTopology& topo,
                                                const std::vector<double>& w, const Patch& patch,
                                                const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                                                double most, int threads) {
  constexpr int kStartsPerLoop = 8;
  const std::vector<std::uint8_t> forbidden = edgesOffPiece(topo, mesh.numTriangles(), faces, kinds);
  std::vector<std::vector<char>> onLoop(2, std::vector<char>(mesh.numVertices(), 0));
  for (int l = 0; l < 2; ++l)
    for (int b : patch.boundary[l]) onLoop[l][patch.globalVertex[b]] = 1;
  std::vector<std::pair<int, std::vector<int>>> tasks;  // start vertex, targets
  for (int l = 0; l < 2; ++l) {
    std::vector<int> targets;  // the other loop's vertices that are not on this loop too
    for (int b : patch.boundary[1 - l])
      if (!onLoop[l][patch.globalVertex[b]]) targets.push_back(patch.globalVertex[b]);
    const auto& loop = patch.boundary[l];
    const int n = static_cast<int>(loop.size());
    for (int k = 0; k < kStartsPerLoop && k < n; ++k) {
      const int start = patch.globalVertex[loop[static_cast<std::size_t>(k) * n / std::min(n, kStartsPerLoop)]];
      if (!onLoop[1 - l][start]) tasks.push_back({start, targets});
    }
  }
  // Through the inside only, or the path would touch its own loop and pinch the piece.
  std::vector<char> inside(mesh.numVertices(), 0);
  for (int g : patch.globalVertex) inside[g] = 1;
  for (int l = 0; l < 2; ++l)
    for (int b : patch.boundary[l]) inside[patch.globalVertex[b]] = 0;
  std::vector<std::vector<int>> paths(tasks.size());
  parallelFor(static_cast<int>(tasks.size()), threads, [&](int k) {
    std::vector<char> through = inside;
    through[tasks[k].first] = 1;
    for (int g : tasks[k].second) through[g] = 1;
    paths[k] = shortestPathBetweenSets(topo, w, {tasks[k].first}, tasks[k].second, through, forbidden);
  });
  std::vector<std::pair<double, std::vector<int>>> byCost;
  for (auto& path : paths) {
    double cost = 0;
    for (int e : path) cost += w[e];
    if (path.empty() || cost >= most) continue;
    std::sort(path.begin(), path.end());
    byCost.push_back({cost, std::move(path)});
  }
  std::sort(byCost.begin(), byCost.end());
  byCost.erase(std::unique(byCost.begin(), byCost.end()), byCost.end());
  std::vector<std::vector<int>> out;
  for (auto& [cost, path] : byCost) out.push_back(std::move(path));
  return out;
}

// A seam with the same piece on both sides, running from seam to seam,
// opens a tube (a limb, a body) or a handle. The one the candidates gave
// may run where no one would cut it; a path between the two loops the
// piece has without it (pathsBetweenLoops) opens the same tube, and takes
// its place when it costs less under W and the piece still passes.
// Only with options.rerouteTubeSeams: judging the big pieces costs the
// teddy 0.2-0.4 s after an alpha change (1.6 s without, the bar is 2 s).
// It runs once, after the greedy removal. Rerouting inside the removal let
// more seams go (man 12.64 -> 11.99; 15 samples summed 177.6 -> 171.5,
// against 173.3 so) but every reroute made the next pass judge the trials
// beside its big piece again (the triceratops' removal 0.35 -> 0.51 s,
// against 0.04 s more so). The teddy's seam across its belly stays: the
// cheaper paths tried left its body over the bounds.
// Returns the number of seams rerouted.
int rerouteSelfSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                     const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds, const SeamRemovalOptions& options,
                     const std::function<bool()>& outOfTime, const PieceTracker& tracker, VerdictCache& verdicts,
                     SeamRemovalStats& stats) {
  constexpr double kLeastGain = 0.02;  // of the seam's W: a smaller gain is not worth moving it
  // Seams shorter than this share of the mesh's bounding-box diagonal stay,
  // and only the cheapest paths are judged: all seams with 4 paths each took
  // the bull's removal to 8.6 s for 10.08 (3.2 s, 10.27 so) and made the
  // triceratops longer (9.61, against 9.43).
  constexpr double kShortestRerouted = 0.1;
  constexpr std::size_t kPathsJudged = 2;
  const double shortest = kShortestRerouted * boundingBoxDiagonal(mesh);
  std::vector<int> seamDegree(mesh.numVertices(), 0);
  auto countSeamDegrees = [&] {
    std::fill(seamDegree.begin(), seamDegree.end(), 0);
    for (int e = 0; e < topo.numEdges(); ++e)
      if (kinds[e])
        for (int v : topo.edges[e]) ++seamDegree[v];
  };
  // The piece on both sides of `segment` when it opens a tube of it, or -1.
  auto tubeOpened = [&](const SeamSegment& segment) {
    if ((segment.kinds & options.keptKinds) || segment.length < shortest ||
        segment.vertices.front() == segment.vertices.back())
      return -1;
    const int piece = tracker.facePiece[topo.edgeFaces[segment.edges.front()].front()];
    for (int e : segment.edges)
      for (int f : topo.edgeFaces[e])
        if (tracker.facePiece[f] != piece) return -1;
    // Both ends on other seams: not a dart.
    return seamDegree[segment.vertices.front()] > 1 && seamDegree[segment.vertices.back()] > 1 ? piece : -1;
  };
  // A segment a reroute ran into or took edges from is no segment any more.
  auto stillWhole = [&](const SeamSegment& segment) {
    for (int e : segment.edges)
      if (!kinds[e]) return false;
    for (std::size_t k = 1; k + 1 < segment.vertices.size(); ++k)
      if (seamDegree[segment.vertices[k]] != 2) return false;
    return true;
  };
  std::unordered_set<std::uint64_t> refused;  // a seam in its piece as it was, which found no way round
  int rerouted = 0;
  for (bool again = true; again;) {
    again = false;
    countSeamDegrees();
    for (const SeamSegment& segment : seamSegments(mesh, topo, kinds, w, nodes)) {
      if (outOfTime()) {
        stats.timedOut = true;
        return rerouted;
      }
      if (!stillWhole(segment)) {
        again = true;
        continue;
      }
      const int piece = tubeOpened(segment);
      if (piece < 0) continue;
      const std::uint64_t key = pieceKey(topo, tracker.faces[piece], kinds) ^ (0x9e3779b97f4a7c15ull * (segment.edges.front() + 1));
      if (refused.count(key)) continue;
      TrialRemoval trial = removeForTrial(topo, segment, false, tracker, kinds);
      if (!trial.valid) continue;
      const std::vector<int>& faces = trial.pieces.front();
      const Patch patch = cutPiece(mesh, topo, faces, kinds);
      double before = 0;
      for (int e : segment.edges) before += w[e];
      std::vector<std::vector<int>> paths;
      if (patch.boundary.size() == 2)
        paths = pathsBetweenLoops(mesh, topo, w, patch, faces, kinds, (1.0 - kLeastGain) * before, options.threads);
      if (paths.size() > kPathsJudged) paths.resize(kPathsJudged);
      // Judged at once; the cheapest that passes is taken.
      for (const auto& path : paths) {
        for (int e : path) kinds[e] = kCut;
        verdicts.request(trial, kinds);
        for (int e : path) kinds[e] = 0;
      }
      verdicts.compute(stats.pieceChecks);
      if (!paths.empty()) ++stats.segmentsTried;
      const std::vector<int>* taken = nullptr;
      for (const auto& path : paths) {
        for (int e : path) kinds[e] = kCut;
        const bool passes = verdicts.allPass(trial, kinds);
        for (int e : path) kinds[e] = 0;  // before any putBack: the path may run along the seam
        if (passes) {
          taken = &path;
          break;
        }
      }
      if (!taken) {
        putBack(trial, kinds);
        refused.insert(key);
        continue;
      }
      for (int e : *taken) kinds[e] = kCut;
      ++rerouted;
      countSeamDegrees();
      again = true;
    }
  }
  return rerouted;
}

// One greedy removal from developable pieces, segments taken in the order
// of removalPriority with `lengthExponent`: its seams, pieces, verdicts and
// figures, kept from step to step (the orders run to their fixed points side
// by side, and the one kept goes on from there).
class GreedyRemoval {
 public:
  GreedyRemoval(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                const std::vector<int>& nodes, std::vector<std::uint8_t> startKinds, const SeamRemovalOptions& options,
                const SourceMesh& source, double lengthExponent)
      : kinds(std::move(startKinds)),
        mesh_(mesh),
        topo_(topo),
        w_(w),
        nodes_(nodes),
        options_(options),
        lengthExponent_(lengthExponent),
        verdicts_(mesh, topo, source, options.maxAreaChange, options.maxMeanDistortion, options.maxPieceWidth,
                  options.threads, options.cutBays),
        start_(std::chrono::steady_clock::now()) {
    stats.lengthExponent = lengthExponent;
    PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
    tracker_.facePiece = std::move(pieces.facePiece);
    tracker_.faces = std::move(pieces.faces);
  }

  void setThreads(int threads) {
    options_.threads = threads;
    verdicts_.setThreads(threads);
  }

  /// Greedy passes until none removes a segment; at the fixed point, once,
  /// the dart pass (options.openDarts), and with `moveSeams` the seam moves,
  /// each followed by more passes when it changed anything.
  void toFixedPoint(bool moveSeams);

  /// The passes after the fixed point: reroutes (options.rerouteTubeSeams)
  /// and crumbs.
  void finish() {
    if (options_.rerouteTubeSeams && !stats.timedOut)
      stats.seamsRerouted +=
          rerouteSelfSeams(mesh_, topo_, w_, nodes_, kinds, options_, outOfTime(), tracker_, verdicts_, stats);
    if (!stats.timedOut) absorbCrumbs(mesh_, topo_, w_, nodes_, kinds, options_, outOfTime(), tracker_, verdicts_, stats);
    verdicts_.tallyWidths(stats);
  }

  std::vector<std::uint8_t> kinds;
  SeamRemovalStats stats;

 private:
  std::function<bool()> outOfTime() const {
    return [this] {
      return (options_.stop && options_.stop->load()) ||
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >
                 options_.timeLimitSeconds;
    };
  }

  const TriMesh& mesh_;
  const MeshTopology& topo_;
  const std::vector<double>& w_;
  const std::vector<int>& nodes_;
  SeamRemovalOptions options_;
  double lengthExponent_;
  VerdictCache verdicts_;
  PieceTracker tracker_;
  std::chrono::steady_clock::time_point start_;
  bool dartPassDone_ = false;
  bool atFixedPoint_ = false;  // toFixedPoint ran (and finish may have run since)
};

void GreedyRemoval::toFixedPoint(bool moveSeams) {
  const TriMesh& mesh = mesh_;
  const MeshTopology& topo = topo_;
  const std::vector<double>& w = w_;
  const std::vector<int>& nodes = nodes_;
  const SeamRemovalOptions& options = options_;
  const double lengthExponent = lengthExponent_;
  VerdictCache& verdicts = verdicts_;
  PieceTracker& tracker = tracker_;
  const std::function<bool()> outOfTime = this->outOfTime();
  bool changed = true;
  bool& dartPassDone = dartPassDone_;
  if (!options.openDarts) dartPassDone = true;
  // For the bay cuts.
  const std::vector<double> lengths = options.cutBays ? edgeLengths(mesh, topo) : std::vector<double>();
  const double meshDiagonal = options.cutBays ? boundingBoxDiagonal(mesh) : 0.0;
  // From a fixed point reached before, the moves come first.
  bool greedyPass = !atFixedPoint_;
  while (changed && !stats.timedOut) {
    changed = false;
    std::vector<SeamSegment> segments;
    if (greedyPass) {
      ++stats.passes;
      segments = seamSegments(mesh, topo, kinds, w, nodes);
    }
    greedyPass = true;
    std::vector<int> order;
    for (int s = 0; s < static_cast<int>(segments.size()); ++s)
      if (!(segments[s].kinds & options.keptKinds)) order.push_back(s);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) {
                       return removalPriority(segments[a], lengthExponent) > removalPriority(segments[b], lengthExponent);
                     });
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (outOfTime()) {
        stats.timedOut = true;
        break;
      }
      ++stats.segmentsTried;
      TrialRemoval trial = removeForTrial(topo, segments[order[i]], options.pruneDarts, tracker, kinds);
      if (!trial.valid) continue;
      if (!verdicts.known(trial, kinds)) {
        // Most trials are refused, so later segments' pieces are judged
        // alongside on the other threads, as if this one stays. Only trials
        // that share no piece with this one or with each other: a removal
        // accepted among them leaves the others' pieces as they were.
        std::vector<int> busy = trial.pieceIds;
        putBack(trial, kinds);
        const int wanted = options.threads > 1 ? kLookahead * options.threads - 1 : 0;
        for (std::size_t ahead = i + 1, taken = 0;
             ahead < order.size() && ahead < i + kLookaheadScan && taken < static_cast<std::size_t>(wanted); ++ahead) {
          const TrialRemoval next = removeForTrial(topo, segments[order[ahead]], options.pruneDarts, tracker, kinds);
          const bool apart = std::none_of(next.pieceIds.begin(), next.pieceIds.end(), [&](int id) {
            return std::find(busy.begin(), busy.end(), id) != busy.end();
          });
          if (next.valid && apart) {
            verdicts.request(next, kinds);
            busy.insert(busy.end(), next.pieceIds.begin(), next.pieceIds.end());
            ++taken;
          }
          putBack(next, kinds);
        }
        // Too few apart to keep the other threads as busy (late in a pass,
        // when few big pieces border every segment, or beside a big piece).
        std::size_t ahead = i + 1;
        queueAsIfRefused(verdicts, options.threads, trial, [&] {
          if (ahead >= order.size() || ahead >= i + kLookaheadScan) return false;
          const TrialRemoval next = removeForTrial(topo, segments[order[ahead++]], options.pruneDarts, tracker, kinds);
          if (next.valid) verdicts.request(next, kinds);
          putBack(next, kinds);
          return true;
        });
        trial = removeForTrial(topo, segments[order[i]], options.pruneDarts, tracker, kinds);
        verdicts.request(trial, kinds);
        verdicts.compute(stats.pieceChecks);
      }
      if (verdicts.allPass(trial, kinds)) {
        accept(trial, tracker);
        ++stats.segmentsRemoved;
        changed = true;
      } else if (options.cutBays && verdicts.failsOnlyOnOutline(trial, kinds)) {
        if (removeWithBayCut(mesh, topo, w, lengths, meshDiagonal, kinds, trial, tracker, verdicts, stats)) {
          ++stats.segmentsRemoved;
          changed = true;
        }
      } else {
        putBack(trial, kinds);
      }
    }
    // At the fixed point, once: segments that cannot go whole go in part,
    // and the pieces they merge may let more segments go.
    if (!changed && !dartPassDone && !stats.timedOut) {
      dartPassDone = true;
      stats.dartsOpened = openIntoDarts(mesh, topo, w, nodes, kinds, options, outOfTime, tracker, verdicts, stats);
      changed = stats.dartsOpened > 0;
    }
    // Then seams move to shorter cuts, and the pieces they part may let more
    // segments go; again at the next fixed point, while any moves.
    if (!changed && moveSeams && !stats.timedOut) {
      const int moved = moveSeamsToShorterCuts(mesh, topo, w, nodes, kinds, options, outOfTime, tracker, verdicts, stats);
      stats.seamsMoved += moved;
      changed = moved > 0;
    }
  }
  atFixedPoint_ = true;
}

}  // namespace

SeamRemovalStats removeSeamsGreedily(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<int>& nodes, std::vector<std::uint8_t>& kinds,
                                     const SeamRemovalOptions& options) {
  const SourceMesh source = sourceMesh(mesh);
  if (options.pruneDarts) pruneDanglingSeams(topo, kinds);
  const int cutsAdded = makePiecesDevelopable(mesh, topo, w, kinds, options, &source);
  // One removal per order, side by side on the threads (each removal alone
  // keeps fewer than 2 threads busy: it judges ahead what it may not need),
  // and the one with the shortest seams is kept; the first on a tie.
  std::vector<double> exponents = options.lengthExponents.empty() ? std::vector<double>{1.5} : options.lengthExponents;
  if (mesh.numTriangles() > options.moreOrdersUpToTriangles) exponents.resize(1);
  const int orders = static_cast<int>(exponents.size());
  SeamRemovalOptions each = options;
  each.threads = std::max(1, options.threads / orders);
  std::vector<std::unique_ptr<GreedyRemoval>> runs(orders);
  parallelFor(orders, options.threads, [&](int k) {
    runs[k] = std::make_unique<GreedyRemoval>(mesh, topo, w, nodes, kinds, each, source, exponents[k]);
    runs[k]->toFixedPoint(false);
    runs[k]->finish();
  });
  int best = 0;
  if (orders > 1) {
    const std::vector<double> lengths = edgeLengths(mesh, topo);
    for (int k = 1; k < orders; ++k)
      if (seamLength(lengths, runs[k]->kinds) < seamLength(lengths, runs[best]->kinds)) best = k;
  }
  // The seam moves go on from the one kept, on all the threads: run in each
  // order, one thread each, they cost the teddy 0.6 s (it has none to
  // move), so 0.25 s. Then the crumbs again, where seams moved.
  GreedyRemoval& kept = *runs[best];
  kept.setThreads(options.threads);
  if (options.moveSeams && !kept.stats.timedOut) {
    const int before = kept.stats.seamsMoved;
    kept.toFixedPoint(true);
    if (kept.stats.seamsMoved > before) kept.finish();
  }
  kinds = std::move(kept.kinds);
  SeamRemovalStats chosen = kept.stats;
  chosen.cutsAdded = cutsAdded;
  chosen.ordersTried = orders;
  chosen.pieceChecks = 0;
  for (const auto& run : runs) chosen.pieceChecks += run->stats.pieceChecks;
  return chosen;
}

}  // namespace plush
