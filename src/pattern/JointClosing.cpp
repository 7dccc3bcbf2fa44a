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
  Eigen::LDLT<Eigen::MatrixXd> ldlt(system);
  if (ldlt.info() != Eigen::Success) throw SolverFailure("joint closing: singular system");
  const Eigen::VectorXd lambda = ldlt.solve(gap);
  Eigen::VectorXd closed = rest - cd.transpose() * lambda;
  if (!closed.allFinite()) throw SolverFailure("joint closing: no finite solution");
  return closed;
}

}  // namespace plush
