// Conformal factor (Ben-Chen, Gotsman and Bunin 2008): the log scale u of the
// conformal map that spreads the Gaussian curvature evenly over the surface.
//
// Solves L u = K - K_target with L = -C the Laplace-Beltrami operator that is
// positive at a minimum, K the angle deficits and K_target = 2*pi*chi*A_i/A
// (the total curvature spread in proportion to vertex area), with the
// area-weighted mean of u fixed to zero. Tips of protrusions, where the metric
// must shrink the most, are local minima of u.
//
// Input: closed, connected manifold mesh. Output: u per vertex (dimensionless).
// Throws SolverFailure when the factorisation fails.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

namespace plush {

Eigen::VectorXd computeConformalFactor(const TriMesh& mesh);

}  // namespace plush
