#include "mesh/PointGrid.h"

#include <algorithm>
#include <cmath>

namespace plush {
namespace {

Eigen::Vector3i cellOf(const Eigen::Vector3d& p, double cell) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell)),
                         static_cast<int>(std::floor(p.z() / cell)));
}

long long keyOf(const Eigen::Vector3i& c) {
  return (static_cast<long long>(c.x() & 0x1fffff) << 42) | (static_cast<long long>(c.y() & 0x1fffff) << 21) |
         static_cast<long long>(c.z() & 0x1fffff);
}

}  // namespace

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell) : points_(std::move(points)), cell_(cell) {
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) cells_.emplace_back(keyOf(cellOf(points_[i], cell_)), i);
  std::sort(cells_.begin(), cells_.end());
}

int PointGrid::nearest(const Eigen::Vector3d& p, double maxDistance) const {
  const Eigen::Vector3i c = cellOf(p, cell_);
  int best = -1;
  double bestSq = INFINITY;
  // Rings of cells around p's cell, until the best point found is nearer
  // than any point of the next ring can be.
  const int rings = static_cast<int>(std::ceil(maxDistance / cell_));
  for (int r = 0; r <= rings; ++r) {
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const long long key = keyOf(c + Eigen::Vector3i(dx, dy, dz));
          for (auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(key, -1));
               it != cells_.end() && it->first == key; ++it) {
            const double d = (points_[it->second] - p).squaredNorm();
            if (d < bestSq) { bestSq = d; best = it->second; }
          }
        }
    if (best >= 0 && std::sqrt(bestSq) <= r * cell_) break;
  }
  return bestSq <= maxDistance * maxDistance ? best : -1;
}

}  // namespace plush
