#include "mesh/NearestPoints.h"

#include <algorithm>

namespace plush {
namespace {
constexpr int kLeaf = 8;  // points searched one by one
}  // namespace

NearestPoints::NearestPoints(const std::vector<Eigen::Vector3d>& points)
    : low_(points.size()), high_(points.size()) {
  tree_.reserve(points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) tree_.push_back({points[i], i});
  build(0, static_cast<int>(tree_.size()));
}

// The range [lo, hi) of tree_ becomes a node: its bounding box is kept at
// its middle, where its median point splits it along the box's longest side.
void NearestPoints::build(int lo, int hi) {
  if (hi - lo <= kLeaf) return;
  const int mid = lo + (hi - lo) / 2;
  Eigen::Vector3d& low = low_[mid];
  Eigen::Vector3d& high = high_[mid];
  low = high = tree_[lo].point;
  for (int k = lo + 1; k < hi; ++k) {
    low = low.cwiseMin(tree_[k].point);
    high = high.cwiseMax(tree_[k].point);
  }
  int axis = 0;
  (high - low).maxCoeff(&axis);
  std::nth_element(tree_.begin() + lo, tree_.begin() + mid, tree_.begin() + hi,
                   [axis](const Entry& a, const Entry& b) { return a.point[axis] < b.point[axis]; });
  build(lo, mid);
  build(mid + 1, hi);
}

// Squared distance from p to the box of the range [lo, hi); 0 for a leaf,
// whose points are as quickly looked at as a box.
double NearestPoints::boxDistanceSq(int lo, int hi, const Eigen::Vector3d& p) const {
  if (hi - lo <= kLeaf) return 0.0;
  const int mid = lo + (hi - lo) / 2;
  return (low_[mid] - p).cwiseMax(p - high_[mid]).cwiseMax(0.0).squaredNorm();
}

// Searches the range [lo, hi), the children whose box may hold a point
// nearer than the best so far, the nearer child first.
void NearestPoints::search(int lo, int hi, const Eigen::Vector3d& p, int& best, double& bestSq) const {
  auto consider = [&](const Entry& e) {
    const double d = (e.point - p).squaredNorm();
    if (d < bestSq || (d == bestSq && (best < 0 || e.index < best))) bestSq = d, best = e.index;
  };
  if (hi - lo <= kLeaf) {
    for (int k = lo; k < hi; ++k) consider(tree_[k]);
    return;
  }
  const int mid = lo + (hi - lo) / 2;
  consider(tree_[mid]);
  std::array<std::array<int, 2>, 2> child{{{lo, mid}, {mid + 1, hi}}};
  std::array<double, 2> distance{boxDistanceSq(lo, mid, p), boxDistanceSq(mid + 1, hi, p)};
  if (distance[1] < distance[0]) std::swap(child[0], child[1]), std::swap(distance[0], distance[1]);
  for (int c = 0; c < 2; ++c)
    if (distance[c] < bestSq) search(child[c][0], child[c][1], p, best, bestSq);
}

int NearestPoints::nearest(const Eigen::Vector3d& p, double maxDistance) const {
  int best = -1;
  double bestSq = maxDistance * maxDistance;
  if (!tree_.empty() && boxDistanceSq(0, static_cast<int>(tree_.size()), p) <= bestSq)
    search(0, static_cast<int>(tree_.size()), p, best, bestSq);
  return best;
}

}  // namespace plush
