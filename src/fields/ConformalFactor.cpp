#include "fields/ConformalFactor.h"

#include "fields/Laplacian.h"
#include "mesh/Errors.h"

#include <Eigen/SparseCholesky>

namespace plush {

Eigen::VectorXd computeConformalFactor(const TriMesh& mesh) {
  const SparseMatrix c = cotanStiffness(mesh);
  const Eigen::VectorXd area = vertexAreas(mesh);
  const Eigen::VectorXd deficit = angleDeficits(mesh);
  const double totalArea = area.sum();
  // The target carries exactly the total deficit, so the right-hand side sums
  // to zero and lies in the range of the singular C.
  const Eigen::VectorXd target = deficit.sum() * area / totalArea;
  // L u = K - K_target with L = -C  <=>  C u = K_target - K.
  const Eigen::VectorXd rhs = target - deficit;

  // C is singular (constants). A tiny mass term makes it definite; because
  // rhs sums to zero, it also fixes the area-weighted mean of u at zero and
  // moves the solution by a relative 1e-8 only.
  const double epsilon = 1e-8 * c.diagonal().mean() / (totalArea / mesh.numVertices());
  SparseMatrix a = c;
  for (int v = 0; v < mesh.numVertices(); ++v) a.coeffRef(v, v) += epsilon * area[v];
  Eigen::SimplicialLDLT<SparseMatrix> solver(a);
  if (solver.info() != Eigen::Success)
    throw SolverFailure("conformal factor: the Laplacian could not be factorised");
  Eigen::VectorXd u = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !u.allFinite())
    throw SolverFailure("conformal factor: the linear solve failed");
  u.array() -= area.dot(u) / totalArea;
  return u;
}

}  // namespace plush
