#include "flatten/PolygonWidth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain, counter-clockwise, no collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

double widthAlong(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& direction) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : points) lo = std::min(lo, p.dot(direction)), hi = std::max(hi, p.dot(direction));
  return hi > lo ? hi - lo : 0.0;
}

double narrowestWidth(const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Eigen::Vector2d> hull = convexHull(points);
  const std::size_t n = hull.size();
  if (n < 3) return 0.0;
  // Rotating calipers: for each edge the farthest vertex, which only moves
  // forward as the edges turn.
  double width = std::numeric_limits<double>::infinity();
  std::size_t far = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % n];
    const double length = (b - a).norm();
    while (cross(a, b, hull[(far + 1) % n]) > cross(a, b, hull[far])) far = (far + 1) % n;
    width = std::min(width, cross(a, b, hull[far]) / length);
  }
  return width;
}

}  // namespace plush
