// Length-preserving flattening of a disk (Boundary First Flattening,
// Sawhney and Crane 2017, with zero scale factor on the boundary; the
// free-boundary variant of Wang 2008's length-preserved flattening).
//
// With u = 0 on the boundary the conformal flattening keeps every boundary
// edge's 3D length, so the two sides of a seam come out equally long. The
// interior scale factors solve  A_II u_I = -Omega_I  (A cotangent stiffness,
// Omega the angle defects); the flat boundary turns by k~ = k + A_BI u_I at
// each boundary vertex; the resulting curve is closed with the smallest
// length-weighted change of its edge lengths; the interior is the harmonic
// extension of the boundary (the coordinates of a conformal map are harmonic).
//
// Input: a disk mesh (Patch::isDisk) and its boundary loop, counter-clockwise.
// Output: one 2D position per vertex, triangles counter-clockwise.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

struct Flattening {
  std::vector<Eigen::Vector2d> uv;    // per vertex, same units as the 3D mesh
  /// Largest relative change |l2D - l3D| / l3D of a boundary edge made by closing the curve.
  double maxBoundaryLengthChange = 0.0;
};

/// Throws SolverFailure when the factorisation fails or the closed curve
/// would need a non-positive edge length. Throws InvalidInput when the loop
/// has fewer than 3 vertices.
Flattening flattenLengthPreserving(const TriMesh& disk, const std::vector<int>& boundaryLoop);

}  // namespace plush
