#include "pattern/JointClosing.h"

#include "mesh/Errors.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace plush {

Eigen::VectorXd closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& rest,
                             const Eigen::VectorXd& stiffness) {
  using Sparse = Eigen::SparseMatrix<double>;
  const int p = static_cast<int>(pieces.size());
  const int m = static_cast<int>(rest.size());
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < p; ++i)
    for (std::size_t k = 0; k < pieces[i].edge.size(); ++k)
      for (int r = 0; r < 2; ++r) entries.emplace_back(2 * i + r, pieces[i].edge[k], pieces[i].tangents(r, k));
  Sparse c(2 * p, m);
  c.setFromTriplets(entries.begin(), entries.end());  // sums a dart's two sides
  // l = L - D C^T lambda,  (C D C^T) lambda = C L,  D = diag(L / stiffness).
  const Eigen::VectorXd freedom = stiffness.size() == m ? Eigen::VectorXd(rest.cwiseQuotient(stiffness)) : rest;
  const Sparse cd = c * freedom.asDiagonal();
  Sparse system = cd * Sparse(c.transpose());
  // Pieces couple only through shared seams, so the system is sparse. It can
  // be rank-deficient (tiny pieces of coarse meshes): a relative 1e-12 on the
  // diagonal picks the least-norm multipliers and changes nothing else.
  const double shift = 1e-12 * (system.diagonal().sum() / std::max(1, 2 * p));
  for (int i = 0; i < 2 * p; ++i) system.coeffRef(i, i) += shift;
  Eigen::SimplicialLDLT<Sparse> solver(system);
  if (solver.info() != Eigen::Success) throw SolverFailure("joint closing: the system could not be factorised");
  const Eigen::VectorXd gap = c * rest;
  const Eigen::VectorXd lambda = solver.solve(gap);
  Eigen::VectorXd closed = rest - Sparse(cd.transpose()) * lambda;
  if (!closed.allFinite()) throw SolverFailure("joint closing: no finite solution");
  if (gap.norm() > 0 && (c * closed).norm() > 1e-6 * rest.sum())
    throw SolverFailure("joint closing: the pieces' outlines cannot all be closed");
  return closed;
}

}  // namespace plush
