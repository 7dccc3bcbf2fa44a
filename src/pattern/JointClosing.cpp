#include "pattern/JointClosing.h"

#include "mesh/Errors.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/Geometry>

#include <cmath>

namespace plush {
namespace {

// mu_p = kTurnStiffness (P / 2 pi)^2, P the piece's perimeter: closing a gap
// g by turning then costs about as much as by spreading it over the lengths
// (g^2 / P either way), so a piece that can close by its lengths mostly does.
constexpr double kTurnStiffness = 1.0;

// The turning of one piece, eliminated: with theta = -X lambda_p the turns
// add schur = B X to the piece's 2 x 2 block (B: 2 x n, column k the change
// of the closing sum per unit turn of edge k, L_k J T_k).
struct Turning {
  Eigen::MatrixXd x;       // n x 2
  Eigen::Matrix2d schur;
};

Turning turning(const ClosingPiece& piece, const Eigen::VectorXd& rest, double stiffness) {
  using Sparse = Eigen::SparseMatrix<double>;
  const int n = static_cast<int>(piece.edge.size());
  Eigen::MatrixXd b(2, n);
  double perimeter = 0.0;
  for (int k = 0; k < n; ++k) {
    const double l = rest[piece.edge[k]];
    b.col(k) = l * Eigen::Vector2d(-piece.tangents(1, k), piece.tangents(0, k));
    perimeter += l;
  }
  // A turn of the whole curve closes nothing: theta is kept to mean zero
  // (B's mean column removed, and the constant mode of K only regularised).
  b.colwise() -= b.rowwise().mean();
  const double mu = kTurnStiffness * stiffness * std::pow(perimeter / (2.0 * M_PI), 2);
  std::vector<Eigen::Triplet<double>> entries;
  double largest = 0.0;
  for (int k = 0; k < n; ++k) {
    const int next = (k + 1) % n;
    const double h = 0.5 * (rest[piece.edge[k]] + rest[piece.edge[next]]);
    const double w = mu / std::max(h, 1e-300);
    entries.emplace_back(k, k, w);
    entries.emplace_back(next, next, w);
    entries.emplace_back(k, next, -w);
    entries.emplace_back(next, k, -w);
    largest = std::max(largest, w);
  }
  for (int k = 0; k < n; ++k) entries.emplace_back(k, k, 1e-10 * largest);
  Sparse k(n, n);
  k.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Sparse> solver(k);
  if (solver.info() != Eigen::Success) throw SolverFailure("joint closing: a piece's turning could not be factorised");
  Turning out;
  out.x = solver.solve(Eigen::MatrixXd(b.transpose()));
  out.schur = b * out.x;
  return out;
}

}  // namespace

JointClosure closeJointly(const std::vector<ClosingPiece>& pieces, const Eigen::VectorXd& rest,
                          const Eigen::VectorXd& stiffness, const Eigen::VectorXd& turnStiffness) {
  using Sparse = Eigen::SparseMatrix<double>;
  const int m = static_cast<int>(rest.size());
  JointClosure out;
  out.lengths = rest;
  for (const ClosingPiece& piece : pieces) out.tangents.push_back(piece.tangents);
  // l = L - D C^T lambda,  theta_p = -X_p lambda_p,
  // (C D C^T + blockdiag(B_p X_p)) lambda = C L,  D = diag(L / stiffness),
  // with rows for the pieces that are not rigid.
  const Eigen::VectorXd freedom = stiffness.size() == m ? Eigen::VectorXd(rest.cwiseQuotient(stiffness)) : rest;
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<int> rowOf(pieces.size(), -1);
  std::vector<Turning> turns(pieces.size());
  int rows = 0;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const ClosingPiece& piece = pieces[p];
    if (piece.rigid) continue;
    rowOf[p] = rows;
    for (std::size_t k = 0; k < piece.edge.size(); ++k)
      for (int r = 0; r < 2; ++r) entries.emplace_back(rows + r, piece.edge[k], piece.tangents(r, k));
    rows += 2;
  }
  if (rows == 0) return out;
  Sparse c(rows, m);
  c.setFromTriplets(entries.begin(), entries.end());  // sums a dart's two sides
  const Sparse cd = c * freedom.asDiagonal();
  Sparse system = cd * Sparse(c.transpose());
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (rowOf[p] < 0) continue;
    const bool given = turnStiffness.size() == static_cast<Eigen::Index>(pieces.size());
    turns[p] = turning(pieces[p], rest, given ? turnStiffness[static_cast<Eigen::Index>(p)] : 1.0);
    for (int r = 0; r < 2; ++r)
      for (int s = 0; s < 2; ++s) system.coeffRef(rowOf[p] + r, rowOf[p] + s) += turns[p].schur(r, s);
  }
  // Pieces couple only through shared seams, so the system is sparse. It can
  // be rank-deficient (tiny pieces of coarse meshes): a relative 1e-12 on the
  // diagonal picks the least-norm multipliers and changes nothing else.
  const double shift = 1e-12 * (system.diagonal().sum() / rows);
  for (int i = 0; i < rows; ++i) system.coeffRef(i, i) += shift;
  Eigen::SimplicialLDLT<Sparse> solver(system);
  if (solver.info() != Eigen::Success) throw SolverFailure("joint closing: the system could not be factorised");
  const Eigen::VectorXd lambda = solver.solve(c * rest);
  out.lengths = rest - Sparse(cd.transpose()) * lambda;
  if (!out.lengths.allFinite()) throw SolverFailure("joint closing: no finite solution");
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (rowOf[p] < 0) continue;
    const ClosingPiece& piece = pieces[p];
    Eigen::VectorXd theta = -turns[p].x * lambda.segment<2>(rowOf[p]);
    // A piece whose turning did not solve keeps its directions; the
    // closing gap then tells (closingGap), and the pattern cuts it again.
    if (!theta.allFinite()) continue;
    // The turns were solved for linearised: what the rotations leave open
    // (their second order) is closed by further turns, Newton steps with
    // the same X.
    const Eigen::LDLT<Eigen::Matrix2d> schur(turns[p].schur);
    for (int step = 0;; ++step) {
      Eigen::Vector2d open = Eigen::Vector2d::Zero();
      double perimeter = 0.0;
      for (Eigen::Index k = 0; k < theta.size(); ++k) {
        out.tangents[p].col(k) = Eigen::Rotation2Dd(theta[k]) * piece.tangents.col(k);
        open += out.lengths[piece.edge[k]] * out.tangents[p].col(k);
        perimeter += std::abs(out.lengths[piece.edge[k]]);
      }
      if (step == 3 || open.norm() <= 1e-13 * perimeter) break;
      const Eigen::VectorXd next = theta - turns[p].x * schur.solve(open);
      if (!next.allFinite()) break;
      theta = next;
    }
  }
  return out;
}

double closingGap(const ClosingPiece& piece, const Eigen::MatrixXd& tangents, const Eigen::VectorXd& lengths) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double perimeter = 0.0;
  for (std::size_t k = 0; k < piece.edge.size(); ++k) {
    sum += lengths[piece.edge[k]] * tangents.col(static_cast<Eigen::Index>(k));
    perimeter += std::abs(lengths[piece.edge[k]]);
  }
  return perimeter > 0 ? sum.norm() / perimeter : 0.0;
}

}  // namespace plush
