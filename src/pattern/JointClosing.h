// Closing the boundaries of all pieces together, with one length per seam
// edge, so the two sides of every seam keep exactly the same length.
//
// Each piece p gives its boundary edges' flat directions T_pk (Boundary
// First Flattening). The lengths l_e, one per seam edge e shared by the two
// sides, minimise sum_e (l_e - L_e)^2 / L_e (L: 3D lengths) subject to every
// piece's curve closing: sum_k l_e(k) T_pk = 0. A KKT system of size 2P.
//
// A piece without interior vertices (a triangle, a strip) adds no rows: it
// is laid out from its edge lengths (flatten/Unfolding.h) and closes at any
// lengths. With rows, a triangle could only change its size, so triangles
// beside a curved piece whose curve needed other lengths shrank as one web
// (to half their size on man.off, to nothing on an ellipsoid's cap).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

struct ClosingPiece {
  std::vector<int> edge;      // seam edge (column) of each boundary edge, in loop order
  Eigen::MatrixXd tangents;   // 2 x boundary edges
  bool rigid = false;         // no interior vertex: no closing condition
};

/// `restLength[e]`: 3D length of seam edge e; `stiffness[e]` (empty: all 1)
/// divides the freedom of edge e, so a stiffer edge changes less.
/// Returns the closed lengths (see closingGap for a piece the solve leaves
/// open). Throws SolverFailure when the system cannot be solved.
Eigen::VectorXd closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& restLength,
                             const Eigen::VectorXd& stiffness = Eigen::VectorXd());

/// How far the piece's curve is from closing with `lengths` (per column):
/// |sum_k l_k T_k| over its perimeter.
double closingGap(const ClosingPiece& piece, const Eigen::VectorXd& lengths);

}  // namespace plush
