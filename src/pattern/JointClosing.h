// Closing the boundaries of all pieces together, with one length per seam
// edge, so the two sides of every seam keep exactly the same length.
//
// Each piece p gives its boundary edges' flat directions T_pk (Boundary
// First Flattening). The lengths l_e, one per seam edge e shared by the two
// sides, minimise sum_e (l_e - L_e)^2 / L_e (L: 3D lengths) subject to every
// piece's curve closing: sum_k l_e(k) T_pk = 0. A KKT system of size 2P.
//
// The directions may also turn a little, by angles theta_pk that bend the
// curve smoothly (cost mu_p sum_k (theta_k - theta_k-1)^2 / h_k, h the
// length at the vertex between): with lengths alone, a piece whose outline
// is mostly seams with itself (a handle's piece, a cut's two sides lie
// antiparallel and close nothing) put its whole gap into the few edges it
// shares with others, which came out much longer than on the toy, and
// was cut again, round after round. Turning adds a 2 x 2 block per piece.
//
// A piece without interior vertices (a triangle, a strip) adds no rows: it
// is laid out from its edge lengths (flatten/Unfolding.h) and closes at any
// lengths. With rows, a triangle could only change its size, so triangles
// beside a curved piece whose curve needed other lengths shrank as one web
// (to a fraction of their size, or to nothing).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

struct ClosingPiece {
  std::vector<int> edge;      // seam edge (column) of each boundary edge, in loop order
  Eigen::MatrixXd tangents;   // 2 x boundary edges
  bool rigid = false;         // no interior vertex: no closing condition
};

struct JointClosure {
  Eigen::VectorXd lengths;                // per seam edge (column)
  std::vector<Eigen::MatrixXd> tangents;  // per piece: its directions, turned (a rigid piece's unchanged)
};

/// `restLength[e]`: 3D length of seam edge e; `stiffness[e]` (empty: all 1)
/// divides the freedom of edge e, so a stiffer edge changes less;
/// `turnStiffness[p]` (empty: all 1) likewise for piece p's turning.
/// See closingGap for a piece the solve leaves open. Throws SolverFailure
/// when the system cannot be solved.
JointClosure closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& restLength,
                          const Eigen::VectorXd& stiffness = Eigen::VectorXd(),
                          const Eigen::VectorXd& turnStiffness = Eigen::VectorXd());

/// How far a curve with directions `tangents` (2 x boundary edges) and
/// `lengths` (per column of piece.edge) is from closing: |sum_k l_k T_k|
/// over its perimeter.
double closingGap(const ClosingPiece& piece, const Eigen::MatrixXd& tangents, const Eigen::VectorXd& lengths);

}  // namespace plush
