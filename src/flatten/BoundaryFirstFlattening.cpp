#include "flatten/BoundaryFirstFlattening.h"

#include "fields/Laplacian.h"
#include "mesh/Errors.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <cmath>

namespace plush {
namespace {

// Splits A into the interior-interior and boundary-interior blocks.
void splitBlocks(const SparseMatrix& a, const std::vector<int>& interiorIndex,
                 const std::vector<int>& boundaryIndex, int ni, int nb, SparseMatrix& aII,
                 SparseMatrix& aBI) {
  std::vector<Eigen::Triplet<double>> ii, bi;
  for (int col = 0; col < a.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
      const int r = static_cast<int>(it.row()), c = static_cast<int>(it.col());
      if (interiorIndex[c] < 0) continue;
      if (interiorIndex[r] >= 0) ii.emplace_back(interiorIndex[r], interiorIndex[c], it.value());
      else bi.emplace_back(boundaryIndex[r], interiorIndex[c], it.value());
    }
  aII.resize(ni, ni);
  aII.setFromTriplets(ii.begin(), ii.end());
  aBI.resize(nb, ni);
  aBI.setFromTriplets(bi.begin(), bi.end());
}

}  // namespace

Flattening flattenLengthPreserving(const TriMesh& disk, const std::vector<int>& loop) {
  const int n = disk.numVertices();
  const int nb = static_cast<int>(loop.size());
  if (nb < 3) throw InvalidInput("flattening: the boundary loop has fewer than 3 vertices");
  std::vector<int> boundaryIndex(n, -1), interiorIndex(n, -1);
  for (int k = 0; k < nb; ++k) boundaryIndex[loop[k]] = k;
  int ni = 0;
  for (int v = 0; v < n; ++v)
    if (boundaryIndex[v] < 0) interiorIndex[v] = ni++;

  const SparseMatrix a = cotanStiffness(disk);
  const Eigen::VectorXd deficit = angleDeficits(disk);  // 2 pi - sum of angles
  SparseMatrix aII, aBI;
  splitBlocks(a, interiorIndex, boundaryIndex, ni, nb, aII, aBI);

  Eigen::SimplicialLDLT<SparseMatrix> solver;
  Eigen::VectorXd uI = Eigen::VectorXd::Zero(ni);
  if (ni > 0) {
    solver.compute(aII);
    if (solver.info() != Eigen::Success) throw SolverFailure("flattening: the Laplacian could not be factorised");
    Eigen::VectorXd omega(ni);
    for (int v = 0; v < n; ++v)
      if (interiorIndex[v] >= 0) omega[interiorIndex[v]] = deficit[v];
    uI = solver.solve(-omega);
  }
  // Boundary turning angles: geodesic curvature k = pi - sum of angles, plus
  // the normal derivative of u (with u_B = 0).
  const Eigen::VectorXd h = ni > 0 ? Eigen::VectorXd(aBI * uI) : Eigen::VectorXd::Zero(nb);
  Eigen::VectorXd length(nb);
  for (int k = 0; k < nb; ++k) length[k] = (disk.positions[loop[(k + 1) % nb]] - disk.positions[loop[k]]).norm();

  // Edge k runs from loop[k] to loop[k+1]; it turns at loop[k] from edge k-1.
  Eigen::MatrixXd tangent(2, nb);
  double angle = 0.0;
  for (int k = 0; k < nb; ++k) {
    if (k > 0) angle += (deficit[loop[k]] - M_PI) + h[k];
    tangent(0, k) = std::cos(angle);
    tangent(1, k) = std::sin(angle);
  }
  // Closing: the smallest change of lengths, weighted by 1/l, with sum l T = 0.
  const Eigen::MatrixXd nInv = length.asDiagonal();
  const Eigen::Matrix2d gram = tangent * nInv * tangent.transpose();
  const Eigen::Vector2d gap = tangent * length;
  const Eigen::VectorXd closed = length - nInv * tangent.transpose() * gram.ldlt().solve(gap);

  Flattening out;
  out.uv.assign(n, Eigen::Vector2d::Zero());
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < nb; ++k) {
    if (!(closed[k] > 0)) throw SolverFailure("flattening: closing the boundary needs a non-positive edge length");
    out.maxBoundaryLengthChange = std::max(out.maxBoundaryLengthChange, std::abs(closed[k] - length[k]) / length[k]);
    out.uv[loop[k]] = p;
    p += closed[k] * tangent.col(k);
  }
  if (ni > 0) {
    Eigen::MatrixXd xB(nb, 2);
    for (int k = 0; k < nb; ++k) xB.row(k) = out.uv[loop[k]].transpose();
    const Eigen::MatrixXd rhs = -(SparseMatrix(aBI.transpose()) * xB);
    const Eigen::MatrixXd xI = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !xI.allFinite())
      throw SolverFailure("flattening: the harmonic extension failed");
    for (int v = 0; v < n; ++v)
      if (interiorIndex[v] >= 0) out.uv[v] = xI.row(interiorIndex[v]).transpose();
  }
  return out;
}

}  // namespace plush
