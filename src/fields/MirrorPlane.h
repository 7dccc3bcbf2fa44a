// Mirror plane: the plane a toy is left-right symmetric about, if it is.
// A plush designer puts the centre-front and centre-back seams on it.
#pragma once

#include "mesh/TriMesh.h"

#include <optional>
#include <vector>

namespace plush {

// A model whose best mirror plane leaves a mean error below this share of
// its diagonal is symmetric (the issue on patterns a maker would cut: about
// 0.01 to 0.015; the triceratops and cow, exactly symmetric, leave about
// 0.002-0.004, docs/experiments.md).
inline constexpr double kSymmetricResidual = 0.015;

struct MirrorPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit length
  // Mean distance of a mirrored vertex to the nearest vertex facing the same
  // way (at most 5 % of the diagonal), over the bounding-box diagonal.
  double meanError = 0.0;

  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p - point); }
  Eigen::Vector3d mirrored(const Eigen::Vector3d& p) const { return p - 2.0 * signedDistance(p) * normal; }
};

/// The best mirror plane through the area centroid, starting from the three
/// principal axes and refined by matching each vertex with the vertex nearest
/// its mirror image; none when even the best one leaves a mean error above
/// `maxMeanError` (a fraction of the bounding-box diagonal).
std::optional<MirrorPlane> findMirrorPlane(const TriMesh& mesh, double maxMeanError = kSymmetricResidual);

/// Every distinct mirror plane found so (at most three, one per principal
/// axis), the best first.
std::vector<MirrorPlane> findMirrorPlanes(const TriMesh& mesh, double maxMeanError = kSymmetricResidual);

}  // namespace plush
