// The joint closing (pattern/JointClosing.h) on pieces made in code.
#include "pattern/JointClosing.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace plush {
namespace {

// A square of n edges per side whose right side is turned by `turn`, sewn
// to itself as a torus is: bottom to top and left to right, each pair of
// sides one seam (the same columns, walked the other way).
ClosingPiece squareSewnToItself(int n, double turn) {
  ClosingPiece piece;
  piece.tangents.resize(2, 4 * n);
  const Eigen::Vector2d sides[4] = {{1, 0}, Eigen::Rotation2Dd(turn) * Eigen::Vector2d(0, 1), {-1, 0}, {0, -1}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < n; ++k) {
      const int column = side == 0 ? k : side == 1 ? n + k : side == 2 ? n - 1 - k : 2 * n - 1 - k;
      piece.edge.push_back(column);
      piece.tangents.col(side * n + k) = sides[side];
    }
  return piece;
}

double largestStretch(const Eigen::VectorXd& lengths, const Eigen::VectorXd& rest) {
  return (lengths - rest).cwiseQuotient(rest).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(JointClosing, APieceSewnToItselfClosesByTurningNotByShrinkingItsSeam) {
  // The two sides of each seam run antiparallel, so lengths close almost
  // nothing: only the 0.01 rad turn of the right side leaves the curve
  // 0.1 open (of 40), and lengths alone could only shrink that seam to
  // nothing. Turning the directions by about 0.01 closes it, exactly
  // after the Newton steps.
  const int n = 10;
  const ClosingPiece piece = squareSewnToItself(n, 0.01);
  const Eigen::VectorXd rest = Eigen::VectorXd::Ones(2 * n);
  ASSERT_GT(closingGap(piece, piece.tangents, rest), 2e-3);

  const JointClosure closed = closeJointly({piece}, rest);
  EXPECT_LT(largestStretch(closed.lengths, rest), 0.01);
  EXPECT_LT(closingGap(piece, closed.tangents[0], closed.lengths), 1e-12);  // the Newton steps close it
  double largestTurn = 0.0;
  for (int k = 0; k < 4 * n; ++k) {
    const Eigen::Vector2d a = piece.tangents.col(k), b = closed.tangents[0].col(k);
    largestTurn = std::max(largestTurn, std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))));
  }
  EXPECT_LT(largestTurn, 0.05);

  // Held from turning, the closing has only the lengths, as before.
  const JointClosure byLengths = closeJointly({piece}, rest, Eigen::VectorXd(), Eigen::VectorXd::Constant(1, 1e12));
  EXPECT_GT(largestStretch(byLengths.lengths, rest), 0.5);
}

TEST(JointClosing, ClosedPiecesSewnTogetherStayAsTheyAre) {
  // Two unit squares sharing a side (column 1): closed already, so neither
  // a length nor a direction changes.
  ClosingPiece left, right;
  left.edge = {0, 1, 2, 3};
  left.tangents.resize(2, 4);
  left.tangents << 1, 0, -1, 0,  //
      0, 1, 0, -1;
  right.edge = {4, 5, 6, 1};  // its left side is the left square's right side
  right.tangents = left.tangents;
  const Eigen::VectorXd rest = Eigen::VectorXd::Ones(7);
  ASSERT_LT(closingGap(right, right.tangents, rest), 1e-15);
  const JointClosure closed = closeJointly({left, right}, rest);
  EXPECT_LT((closed.lengths - rest).cwiseAbs().maxCoeff(), 1e-12);
  for (int p = 0; p < 2; ++p)
    EXPECT_LT((closed.tangents[p] - (p ? right : left).tangents).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace plush
