// The best rigid motion of one point set onto another (Kabsch 1976): the
// rotation and translation minimising sum w_i |R p_i + t - q_i|^2, with no
// reflection. Used to set the stuffed toy onto the model before measuring
// how far it is from it, so that the toy moving or turning as a whole is
// not counted as deviation.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

/// `from`, `to` and `weights` have one entry per point; weights >= 0, not all 0.
RigidMotion bestRigidFit(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                         const std::vector<double>& weights);

}  // namespace plush
