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
/// Laplacian of the whole mesh, while the flow itself soon collapses the
/// mesh to a small share of its vertices. A mesh with more vertices than
/// this is coarsened to it first, by the flow's own edge collapse, which
/// takes most of the skeleton's time away. A smaller budget moves the
/// skeleton, and with it the seams, more: of the budgets tried, this one
/// made the fewest patterns worse.
constexpr int kSkeletonFlowVertices = 6000;

/// Input: closed, oriented manifold mesh. Throws SolverFailure if CGAL fails.
/// Every mesh vertex gets the node of the coarse vertex it collapsed into.
CurveSkeleton computeCurveSkeleton(const TriMesh& mesh, int flowVertices = kSkeletonFlowVertices);

}  // namespace plush
