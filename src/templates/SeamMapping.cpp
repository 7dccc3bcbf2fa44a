#include "templates/SeamMapping.h"

#include "templates/SphericalMap.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <limits>

namespace plush {
namespace {

constexpr double kAnchorWeight = 0.1;  // of each axis direction, against 1 per structure line

Eigen::Vector3d sphereCentre(const std::vector<Eigen::Vector3d>& onSphere, const std::vector<int>& loop) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v : loop) c += onSphere[v];
  return c.norm() > 1e-12 ? Eigen::Vector3d(c.normalized()) : Eigen::Vector3d::UnitX();
}

}  // namespace

Eigen::Matrix3d alignSpheres(const MappableComponent& from, const MappableComponent& to, const TemplateMatch& match) {
  // Template normalised point z is component normalised point flip^T z.
  const Eigen::Matrix3d first = to.descriptor->frame.axes * match.flip.transpose() * from.descriptor->frame.axes.transpose();
  std::vector<Eigen::Vector3d> targets;
  for (const auto& loop : *to.structureLines) targets.push_back(sphereCentre(*to.onSphere, loop));
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k)
    for (double s : {1.0, -1.0}) {
      const Eigen::Vector3d a = s * Eigen::Vector3d::Unit(k);
      h += kAnchorWeight * a * a.transpose();
    }
  if (targets.empty()) return first;
  for (const auto& loop : *from.structureLines) {
    const Eigen::Vector3d p = first * sphereCentre(*from.onSphere, loop);
    const Eigen::Vector3d* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& q : targets)
      if ((q - p).squaredNorm() < best) best = (q - p).squaredNorm(), nearest = &q;
    h += (*nearest) * p.transpose();
  }
  // The rotation R maximising sum w q^T R p (Kabsch): U V^T of H = sum w q p^T.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose() * first;
}

std::vector<std::vector<SurfacePoint>> mapSeams(const std::vector<std::vector<SurfacePoint>>& seams,
                                                const MappableComponent& from, const MappableComponent& to,
                                                const Eigen::Matrix3d& rotation) {
  const SphereLocator locator(*to.mesh, *to.onSphere);
  std::vector<std::vector<SurfacePoint>> out;
  for (const auto& seam : seams) {
    std::vector<SurfacePoint> mapped;
    for (const SurfacePoint& p : seam) {
      const auto& t = from.mesh->triangles[p.face];
      const Eigen::Vector3d s = p.barycentric[0] * (*from.onSphere)[t[0]] + p.barycentric[1] * (*from.onSphere)[t[1]] +
                                p.barycentric[2] * (*from.onSphere)[t[2]];
      mapped.push_back(locator.locate(rotation * s));
    }
    out.push_back(std::move(mapped));
  }
  return out;
}

}  // namespace plush
