// Mean and Gaussian curvature per vertex.
//
// Input: a closed or open manifold mesh, oriented outward.
// Output (one value per vertex, units 1/length and 1/length^2):
//   mean     H = |C x|_i / (2 A_i), positive where the surface is convex
//            (1/r on a sphere of radius r), negative where it is concave;
//   gaussian K = angle deficit_i / A_i (its area integral is 2*pi*chi).
// C is the cotangent stiffness and A the mixed Voronoi area (fields/Laplacian.h).
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

namespace plush {

struct CurvatureField {
  Eigen::VectorXd mean;
  Eigen::VectorXd gaussian;
};

CurvatureField computeCurvature(const TriMesh& mesh);

}  // namespace plush
