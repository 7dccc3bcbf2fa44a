// Shortest paths under the seam cost W between extreme points: the
// structural seam candidates (seed chapter 5.2).
#pragma once

#include "mesh/MeshTopology.h"

#include <vector>

namespace plush {

/// One Dijkstra per source over the mesh's edges with weights `w` (>= 0),
/// run on `threads` threads; returns, for every pair i < j of `sources`, the
/// path from sources[i] to sources[j] as topology edge indices (empty when
/// unreachable). Ties are broken by vertex index, so the result does not
/// depend on the thread count.
std::vector<std::vector<int>> allPairsShortestPaths(const MeshTopology& topo, const std::vector<double>& w,
                                                    const std::vector<int>& sources, int threads = 2);

/// Shortest path from any vertex of `from` to any vertex of `to`, moving only
/// through vertices with allowed[v] != 0 (the end vertices included); edges
/// with forbidden[e] != 0 are not used. Empty when there is none.
std::vector<int> shortestPathBetweenSets(const MeshTopology& topo, const std::vector<double>& w,
                                         const std::vector<int>& from, const std::vector<int>& to,
                                         const std::vector<char>& allowed, const std::vector<std::uint8_t>& forbidden);

}  // namespace plush
