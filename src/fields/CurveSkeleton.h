// Curve skeleton by CGAL's mean curvature flow (Tagliasacchi et al. 2012).
// CGAL stays inside CurveSkeleton.cpp.
#pragma once

#include "mesh/TriMesh.h"

#include <array>
#include <vector>

namespace plush {

struct CurveSkeleton {
  std::vector<Eigen::Vector3d> nodes;      // positions, mesh units
  std::vector<std::array<int, 2>> edges;   // node pairs
  std::vector<int> vertexNode;             // the node each mesh vertex collapsed onto
};

/// The flow's first steps cost most: each solves a system in the squared
/// Laplacian of the whole mesh (on the teddy's 14k vertices 0.45 to 0.68 s a
/// step: 2.0 s of the skeleton's 2.5 s went into the first 4 steps), while
/// the flow itself collapses the mesh to 2k vertices within 10 steps. A
/// mesh with more vertices than this is coarsened to it first, by the
/// flow's own edge collapse: the teddy's skeleton takes 0.75 s instead of
/// 2.0-2.3 s. (Of the budgets tried on the 77 closed samples, 6000 changed
/// the fewest patterns for the worse: 3, by at most 0.6 in seam length over
/// sqrt(area), against 5 at 4000 and 6 at 3000, where anchor_dense got a
/// piece wider than the fabric.)
constexpr int kSkeletonFlowVertices = 6000;

/// Input: closed, oriented manifold mesh. Throws SolverFailure if CGAL fails.
/// Every mesh vertex gets the node of the coarse vertex it collapsed into.
CurveSkeleton computeCurveSkeleton(const TriMesh& mesh, int flowVertices = kSkeletonFlowVertices);

}  // namespace plush
