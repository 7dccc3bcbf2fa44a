// PointGrid: nearest-point queries over a fixed point set (mesh vertices,
// face centroids), on a uniform grid of cubes.
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace plush {

/// Nearest-point queries over a fixed point set, on a uniform grid of
/// `cell`-sized cubes (points spread over a surface: a query looks at a few).
class PointGrid {
 public:
  PointGrid(std::vector<Eigen::Vector3d> points, double cell);
  /// The index of the point nearest p; -1 when none is within `maxDistance`.
  int nearest(const Eigen::Vector3d& p, double maxDistance) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  double cell_;
  std::vector<std::pair<long long, int>> cells_;  // (cell key, point), sorted
};

}  // namespace plush
