// Cotangent Laplacian and lumped mass matrix of a triangle mesh.
//
// Inputs: mesh with V vertices (non-degenerate triangles).
// Outputs:
//   cotanStiffness: V x V sparse, symmetric positive semi-definite,
//     C_ij = -(cot a_ij + cot b_ij) / 2 for an edge ij, C_ii = -sum_j C_ij.
//     The Laplace-Beltrami operator that is positive at a minimum is L = -C
//     (integrated form: (L u)_i ~ area_i * Delta u(i)). Units: dimensionless.
//   vertexAreas: V, mixed Voronoi areas (Meyer et al. 2003), units of length^2;
//     they sum to the surface area.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace plush {

using SparseMatrix = Eigen::SparseMatrix<double>;

SparseMatrix cotanStiffness(const TriMesh& mesh);

/// The cotangent of a corner from |u x v| and u . v of its two edge vectors,
/// clamped as cotanStiffness clamps it (needle triangles).
double cornerCotangent(double sine, double cosine);

Eigen::VectorXd vertexAreas(const TriMesh& mesh);

/// Per triangle t and k: the angle and half the cotangent of the corner at
/// t[(k + 2) % 3], opposite the edge t[k] t[(k + 1) % 3]. Made once per mesh
/// for whoever flattens many pieces cut from its triangles (the seam removal).
struct CornerTable {
  std::vector<std::array<double, 3>> angle, halfCotangent;
};
CornerTable cornerTable(const TriMesh& mesh);

/// Angle deficit 2*pi - sum of corner angles at each vertex (integrated
/// Gaussian curvature; sums to 2*pi*chi on a closed mesh).
Eigen::VectorXd angleDeficits(const TriMesh& mesh);

/// Area-weighted outward vertex normals (unit length).
std::vector<Eigen::Vector3d> vertexNormals(const TriMesh& mesh);

}  // namespace plush
