// How far a point is from a mesh's seams, in tests that check a seam runs
// through (or keeps off) a place.
#pragma once

#include "mesh/MeshTopology.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace plush::testing {

/// The distance from `p` to the nearest seam edge (`kinds[e]` != 0) of `mesh`.
inline double distanceToSeamEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                                  const Eigen::Vector3d& p) {
  double nearest = INFINITY;
  for (int e = 0; e < topo.numEdges(); ++e) {
    if (!kinds[e]) continue;
    const Eigen::Vector3d a = mesh.positions[topo.edges[e][0]], b = mesh.positions[topo.edges[e][1]];
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * (b - a) - p).norm());
  }
  return nearest;
}

}  // namespace plush::testing
