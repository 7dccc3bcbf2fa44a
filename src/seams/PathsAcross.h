// Paths across a disk piece between opposite outline vertices: the cuts
// tried when a piece must fall in two (seams/DevelopableCuts) and when a
// seam moves to a shorter cut (removal/SeamMoves).
#pragma once

#include "flatten/Patch.h"
#include "mesh/MeshTopology.h"
#include "seams/ShortestPaths.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace plush {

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

}  // namespace plush
