// NearestPoints: nearest-point queries over a fixed point set (mesh vertices,
// face centroids), on a k-d tree.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace plush {

/// Nearest-point queries over a fixed point set. Built in O(n log n); a query
/// visits O(log n) points however the points are spread (a uniform grid
/// did not: the rim of a cone's 100,000 faces fell into one cell, and a query
/// far from every point went through every cell within its distance).
class NearestPoints {
 public:
  explicit NearestPoints(const std::vector<Eigen::Vector3d>& points);
  /// The index of the point nearest p; -1 when none is within `maxDistance`.
  /// Of points at the same distance, the one of the smaller index among those
  /// the search meets (it does not go through every copy of a point).
  int nearest(const Eigen::Vector3d& p, double maxDistance) const;

 private:
  void build(int lo, int hi);
  double boxDistanceSq(int lo, int hi, const Eigen::Vector3d& p) const;
  void search(int lo, int hi, const Eigen::Vector3d& p, int& best, double& bestSq) const;

  struct Entry {
    Eigen::Vector3d point;
    int index;
  };
  std::vector<Entry> tree_;                 // the points, in the order of the implicit tree
  std::vector<Eigen::Vector3d> low_, high_;  // box of the node whose median is at k
};

}  // namespace plush
