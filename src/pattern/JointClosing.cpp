#include "pattern/JointClosing.h"

#include "mesh/Errors.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace plush {

Eigen::VectorXd closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& rest,
                             const Eigen::VectorXd& stiffness) {
  using Sparse = Eigen::SparseMatrix<double>;
  const int m = static_cast<int>(rest.size());
  // l = L - D C^T lambda,  (C D C^T) lambda = C L,  D = diag(L / stiffness),
  // with rows for the pieces that are not rigid.
  const Eigen::VectorXd freedom = stiffness.size() == m ? Eigen::VectorXd(rest.cwiseQuotient(stiffness)) : rest;
  std::vector<Eigen::Triplet<double>> entries;
  int rows = 0;
  for (const ClosingPiece& piece : pieces) {
    if (piece.rigid) continue;
    for (std::size_t k = 0; k < piece.edge.size(); ++k)
      for (int r = 0; r < 2; ++r) entries.emplace_back(rows + r, piece.edge[k], piece.tangents(r, k));
    rows += 2;
  }
  if (rows == 0) return rest;
  Sparse c(rows, m);
  c.setFromTriplets(entries.begin(), entries.end());  // sums a dart's two sides
  const Sparse cd = c * freedom.asDiagonal();
  Sparse system = cd * Sparse(c.transpose());
  // Pieces couple only through shared seams, so the system is sparse. It can
  // be rank-deficient (tiny pieces of coarse meshes): a relative 1e-12 on the
  // diagonal picks the least-norm multipliers and changes nothing else.
  const double shift = 1e-12 * (system.diagonal().sum() / rows);
  for (int i = 0; i < rows; ++i) system.coeffRef(i, i) += shift;
  Eigen::SimplicialLDLT<Sparse> solver(system);
  if (solver.info() != Eigen::Success) throw SolverFailure("joint closing: the system could not be factorised");
  const Eigen::VectorXd lambda = solver.solve(c * rest);
  Eigen::VectorXd closed = rest - Sparse(cd.transpose()) * lambda;
  if (!closed.allFinite()) throw SolverFailure("joint closing: no finite solution");
  return closed;
}

double closingGap(const ClosingPiece& piece, const Eigen::VectorXd& lengths) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double perimeter = 0.0;
  for (std::size_t k = 0; k < piece.edge.size(); ++k) {
    sum += lengths[piece.edge[k]] * piece.tangents.col(static_cast<Eigen::Index>(k));
    perimeter += std::abs(lengths[piece.edge[k]]);
  }
  return perimeter > 0 ? sum.norm() / perimeter : 0.0;
}

}  // namespace plush
