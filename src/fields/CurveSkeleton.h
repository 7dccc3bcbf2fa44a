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

/// Input: closed, oriented manifold mesh. Throws SolverFailure if CGAL fails.
CurveSkeleton computeCurveSkeleton(const TriMesh& mesh);

}  // namespace plush
