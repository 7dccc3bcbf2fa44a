#include "pattern/JointClosing.h"

#include "mesh/Errors.h"

#include <Eigen/Dense>

namespace plush {

Eigen::VectorXd closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& rest,
                             const Eigen::VectorXd& stiffness) {
  const int p = static_cast<int>(pieces.size());
  const int m = static_cast<int>(rest.size());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2 * p, m);
  for (int i = 0; i < p; ++i)
    for (std::size_t k = 0; k < pieces[i].edge.size(); ++k)
      c.block<2, 1>(2 * i, pieces[i].edge[k]) += pieces[i].tangents.col(k);
  // l = L - D C^T lambda,  (C D C^T) lambda = C L,  D = diag(L / stiffness).
  const Eigen::VectorXd freedom = stiffness.size() == m ? Eigen::VectorXd(rest.cwiseQuotient(stiffness)) : rest;
  const Eigen::MatrixXd cd = c * freedom.asDiagonal();
  const Eigen::MatrixXd system = cd * c.transpose();
  const Eigen::VectorXd gap = c * rest;
  // Rank-deficient when a piece's closure rows depend on others (tiny
  // pieces of a coarse mesh): the least-squares solution of the complete
  // orthogonal decomposition still closes every curve that can be closed.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(system);
  const Eigen::VectorXd lambda = cod.solve(gap);
  Eigen::VectorXd closed = rest - cd.transpose() * lambda;
  if (!closed.allFinite()) throw SolverFailure("joint closing: no finite solution");
  if (gap.norm() > 0 && (c * closed).norm() > 1e-6 * rest.sum())
    throw SolverFailure("joint closing: the pieces' outlines cannot all be closed");
  return closed;
}

}  // namespace plush
