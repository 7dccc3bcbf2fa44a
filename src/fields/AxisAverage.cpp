#include "fields/AxisAverage.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace plush {

AxisAverage averageAxis(const Eigen::Vector3d* directions, const double* weights, int count) {
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  for (int i = 0; i < count; ++i) tensor += weights[i] * directions[i] * directions[i].transpose();
  AxisAverage result;
  if (!(tensor.trace() > 0)) return result;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(tensor);
  result.axis = eig.eigenvectors().col(2).normalized();  // eigenvalues ascend
  for (int i = 0; i < count; ++i) result.agreement += weights[i] * std::abs(directions[i].dot(result.axis));
  return result;
}

}  // namespace plush
