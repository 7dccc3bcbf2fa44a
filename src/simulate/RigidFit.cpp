#include "simulate/RigidFit.h"

#include <Eigen/Dense>

namespace plush {

RigidMotion bestRigidFit(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                         const std::vector<double>& weights) {
  double total = 0;
  Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    total += weights[i];
    cf += weights[i] * from[i];
    ct += weights[i] * to[i];
  }
  RigidMotion m;
  if (!(total > 0)) return m;
  cf /= total, ct /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) covariance += weights[i] * (to[i] - ct) * (from[i] - cf).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) flip(2, 2) = -1;  // a rotation, not a mirror
  m.rotation = svd.matrixU() * flip * svd.matrixV().transpose();
  m.translation = ct - m.rotation * cf;
  return m;
}

}  // namespace plush
