#include "pattern/GrainLine.h"

#include "flatten/PolygonWidth.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {

Eigen::Vector2d grainDirection(const PatternPiece& piece, const Eigen::Vector3d& axis) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double area = 0.0;
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  const Eigen::Vector3d d = axis.normalized();
  for (const auto& t : piece.triangles) {
    Eigen::Matrix<double, 3, 2> e;
    e.col(0) = piece.vertices3d[t[1]] - piece.vertices3d[t[0]];
    e.col(1) = piece.vertices3d[t[2]] - piece.vertices3d[t[0]];
    Eigen::Matrix2d f;
    f.col(0) = piece.vertices2d[t[1]] - piece.vertices2d[t[0]];
    f.col(1) = piece.vertices2d[t[2]] - piece.vertices2d[t[0]];
    const Eigen::Matrix2d gram = e.transpose() * e;
    const double a = 0.5 * e.col(0).cross(e.col(1)).norm();
    if (a <= 0 || std::abs(gram.determinant()) < 1e-18) continue;
    // The differential maps e to f and the normal to zero: J = F (E^T E)^-1 E^T.
    const Eigen::Matrix<double, 2, 3> jacobian = f * gram.inverse() * e.transpose();
    sum += a * (jacobian * d);
    area += a;
  }
  if (area > 0 && sum.norm() > 0.25 * area) return sum.normalized();
  // Nearly normal to the axis everywhere: along the piece's longest extent.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : piece.vertices2d) mean += p;
  mean /= std::max<std::size_t>(1, piece.vertices2d.size());
  for (const auto& p : piece.vertices2d) spread += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(spread);
  Eigen::Vector2d longAxis = solver.eigenvectors().col(1);
  return longAxis.norm() > 0 ? longAxis.normalized() : Eigen::Vector2d::UnitY();
}

double grainTurnToFit(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& grain, double widthMm) {
  auto widthAcross = [&](double degrees) {
    const double a = std::atan2(grain.y(), grain.x()) + degrees * M_PI / 180.0;
    return widthAlong(outline, Eigen::Vector2d(-std::sin(a), std::cos(a)));
  };
  for (int step = 0; step <= 90; ++step)
    for (const int sign : {1, -1})
      if (widthAcross(sign * step) <= widthMm) return sign * step;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace plush
