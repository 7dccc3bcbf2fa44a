#include "seams/DevelopableCuts.h"

#include "fields/Laplacian.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "mesh/Normalize.h"
#include "seams/PathsAcross.h"
#include "seams/PieceCheck.h"
#include "seams/ShortestPaths.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace plush {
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
  // Each round judges every face once: the removal's work budget counts them.
  std::int64_t facesJudged = 0;
  auto outOfWork = [&] {
    return (options.stop && options.stop->load()) || facesJudged > options.workBudgetFaces;
  };
  while (cuts < options.maxCuts && !outOfWork()) {
    facesJudged += mesh.numTriangles();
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

}  // namespace plush
