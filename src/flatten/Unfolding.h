// A disk without interior vertices (a triangle, a strip or fan of them) is
// flat already: laid out triangle by triangle from its edge lengths it needs
// no solve and no closing, and any boundary lengths that keep each triangle
// a triangle give a closed outline.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

/// Flat positions of `disk`'s vertices, its triangles counter-clockwise:
/// boundary edge k (loop[k] to loop[k+1]) gets `loopLengths[k]`, every other
/// edge its 3D length. Precondition: every vertex is on `loop` (no interior
/// vertex) and the triangles form a disk. Throws SolverFailure when the
/// lengths of a triangle break the triangle inequality.
std::vector<Eigen::Vector2d> unfoldFromLengths(const TriMesh& disk, const std::vector<int>& loop,
                                               const Eigen::VectorXd& loopLengths);

}  // namespace plush
