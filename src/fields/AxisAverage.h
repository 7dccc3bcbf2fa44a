// Weighted average of line directions (axes without sign).
//
// Averaging signed vectors can cancel (b and -b are the same bone axis), so
// the average is the dominant eigenvector of the structure tensor
// T = sum_i w_i b_i b_i^T, and the agreement is sum_i w_i |cos phi_i| with
// phi_i the angle between b_i and that axis (seed eq. 5.6).
#pragma once

#include <Eigen/Core>

namespace plush {

struct AxisAverage {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // unit, or zero when no direction has weight
  double agreement = 0.0;                          // in [0, sum w]; 1 when all agree and sum w = 1
};

/// `directions[i]` unit or zero vectors, `weights[i]` >= 0, i < count.
AxisAverage averageAxis(const Eigen::Vector3d* directions, const double* weights, int count);

}  // namespace plush
