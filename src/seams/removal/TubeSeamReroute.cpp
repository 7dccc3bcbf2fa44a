#include "seams/removal/GreedyRemoval.h"

#include "flatten/Patch.h"
#include "mesh/Normalize.h"
#include "seams/Pieces.h"
#include "seams/ShortestPaths.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <unordered_set>
#include <utility>

namespace plush::removal {
namespace {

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

}  // namespace

// A seam with the same piece on both sides, running from seam to seam,
// opens a tube (a limb, a body) or a handle. The one the candidates gave
// may run where no one would cut it; a path between the two loops the
// piece has without it (pathsBetweenLoops) opens the same tube, and takes
// its place when it costs less under W and the piece still passes.
// Only with options.rerouteTubeSeams: judging the big pieces takes new
// seams after an alpha change too close to the 2 s bar.
// It runs once, after the greedy removal. Rerouting inside the removal let
// more seams go, but every reroute made the next pass judge the trials
// beside its big piece again: much more time for slightly shorter seams.
// A long seam along a body may stay: every cheaper path may leave the piece
// over the bounds.
// Returns the number of seams rerouted.
int GreedyRemoval::rerouteSelfSeams() {
  constexpr double kLeastGain = 0.02;  // of the seam's W: a smaller gain is not worth moving it
  // Seams shorter than this share of the mesh's bounding-box diagonal stay,
  // and only the cheapest paths are judged: all seams with more paths each
  // took a removal more than twice as long for slightly shorter seams, and
  // made others longer.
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
      if (outOfWork()) {
        stats.budgetSpent = true;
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
      verdicts.compute(stats);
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

}  // namespace plush::removal
