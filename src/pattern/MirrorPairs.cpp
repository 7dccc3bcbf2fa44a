#include "pattern/MirrorPairs.h"

#include "pattern/PieceShape.h"

#include <cmath>
#include <limits>

namespace plush {
namespace {

constexpr int kSamples = 128;

// The outline resampled at kSamples points evenly spaced by arc length,
// centred on its mean.
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& polygon, double& perimeter) {
  perimeter = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) perimeter += (polygon[(k + 1) % polygon.size()] - polygon[k]).norm();
  std::vector<Eigen::Vector2d> out;
  out.reserve(kSamples);
  std::size_t k = 0;
  double walked = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double target = perimeter * i / kSamples;
    while (k + 1 < polygon.size() &&
           walked + (polygon[(k + 1) % polygon.size()] - polygon[k]).norm() < target)
      walked += (polygon[(k + 1) % polygon.size()] - polygon[k]).norm(), ++k;
    const Eigen::Vector2d a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    const double len = (b - a).norm();
    out.push_back(len > 0 ? a + (target - walked) / len * (b - a) : a);
  }
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : out) mean += p;
  mean /= kSamples;
  for (auto& p : out) p -= mean;
  return out;
}

// Largest point distance between a and b after the best rotation of b,
// over every cyclic shift of b.
double bestFit(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (int shift = 0; shift < kSamples; ++shift) {
    double dot = 0.0, cross = 0.0;
    for (int i = 0; i < kSamples; ++i) {
      const Eigen::Vector2d& p = a[i];
      const Eigen::Vector2d& q = b[(i + shift) % kSamples];
      dot += p.dot(q);
      cross += q.x() * p.y() - q.y() * p.x();
    }
    const double angle = std::atan2(cross, dot), c = std::cos(angle), s = std::sin(angle);
    double worst = 0.0;
    for (int i = 0; i < kSamples && worst < best; ++i) {
      const Eigen::Vector2d& q = b[(i + shift) % kSamples];
      worst = std::max(worst, (a[i] - Eigen::Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y())).norm());
    }
    best = std::min(best, worst);
  }
  return best;
}

}  // namespace

int findMirrorPairs(Pattern& pattern, double toleranceMm) {
  const std::size_t n = pattern.pieces.size();
  std::vector<std::vector<Eigen::Vector2d>> shapes(n), mirrored(n);
  std::vector<double> areas(n), perimeters(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Eigen::Vector2d> polygon = outlinePoints(pattern.pieces[i]);
    areas[i] = polygonArea(polygon);
    shapes[i] = resample(polygon, perimeters[i]);
    // Mirrored in x and walked backwards, so it is counter-clockwise again.
    std::vector<Eigen::Vector2d> flipped(polygon.rbegin(), polygon.rend());
    for (auto& p : flipped) p.x() = -p.x();
    double unused;
    mirrored[i] = resample(flipped, unused);
  }
  std::vector<char> paired(n, 0);
  int pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n && !paired[i]; ++j) {
      if (paired[j] || std::abs(areas[i] - areas[j]) > 0.02 * std::max(areas[i], areas[j])) continue;
      if (std::abs(perimeters[i] - perimeters[j]) > 2.0 * toleranceMm) continue;
      if (bestFit(shapes[i], mirrored[j]) > toleranceMm) continue;
      pattern.pieces[j].mirrorOf = pattern.pieces[i].id;
      paired[i] = paired[j] = 1;
      ++pairs;
    }
  }
  return pairs;
}

}  // namespace plush
