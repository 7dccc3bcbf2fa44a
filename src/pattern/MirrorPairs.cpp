#include "pattern/MirrorPairs.h"

#include "pattern/PieceShape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace plush {
namespace {

constexpr int kSamples = 128;

// The outline resampled at kSamples points evenly spaced by arc length,
// centred on its mean.
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& polygon, double& perimeter) {
  std::vector<Eigen::Vector2d> out = resampledByArcLength(polygon, kSamples, &perimeter);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : out) mean += p;
  mean /= kSamples;
  for (auto& p : out) p -= mean;
  return out;
}

double distanceToPolyline(const std::vector<Eigen::Vector2d>& closed, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < closed.size(); ++k) {
    const Eigen::Vector2d a = closed[k], d = closed[(k + 1) % closed.size()] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).squaredNorm());
  }
  return std::sqrt(best);
}

// The largest distance between the outlines a and b (resampled, centred)
// after the rotation of b that fits its samples to a's best in the least
// squares sense, over every cyclic shift of b's samples. Distances are to
// the other resampled polygon, so where the samples start does not matter.
double bestFit(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double bestSquares = std::numeric_limits<double>::infinity(), bestAngle = 0.0;
  for (int shift = 0; shift < kSamples; ++shift) {
    double dot = 0.0, cross = 0.0, squares = 0.0;
    for (int i = 0; i < kSamples; ++i) {
      const Eigen::Vector2d& p = a[i];
      const Eigen::Vector2d& q = b[(i + shift) % kSamples];
      dot += p.dot(q);
      cross += q.x() * p.y() - q.y() * p.x();
      squares += p.squaredNorm() + q.squaredNorm();
    }
    // Sum of squared distances after the best rotation: |a|^2 + |b|^2 - 2 |(dot, cross)|.
    squares -= 2.0 * std::hypot(dot, cross);
    if (squares < bestSquares) bestSquares = squares, bestAngle = std::atan2(cross, dot);
  }
  const double c = std::cos(bestAngle), s = std::sin(bestAngle);
  std::vector<Eigen::Vector2d> turned;
  for (const auto& q : b) turned.emplace_back(c * q.x() - s * q.y(), s * q.x() + c * q.y());
  double worst = 0.0;
  for (const auto& p : turned) worst = std::max(worst, distanceToPolyline(a, p));
  for (const auto& p : a) worst = std::max(worst, distanceToPolyline(turned, p));
  return worst;
}

// The outline mirrored in x and walked backwards, so it is counter-clockwise again.
std::vector<Eigen::Vector2d> mirroredOutline(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<Eigen::Vector2d> flipped(polygon.rbegin(), polygon.rend());
  for (auto& p : flipped) p.x() = -p.x();
  return flipped;
}

// Whether `image` is `piece` mirrored vertex for vertex in x (as a mirror
// pattern makes its twins), to rounding.
bool isVertexMirror(const PatternPiece& piece, const PatternPiece& image) {
  if (piece.vertices2d.size() != image.vertices2d.size() || piece.outline.size() != image.outline.size()) return false;
  for (std::size_t v = 0; v < piece.vertices2d.size(); ++v)
    if ((image.vertices2d[v] - Eigen::Vector2d(-piece.vertices2d[v].x(), piece.vertices2d[v].y())).norm() > 1e-6)
      return false;
  return true;
}

}  // namespace

int findMirrorPairs(Pattern& pattern, double toleranceMm) {
  const std::size_t n = pattern.pieces.size();
  std::vector<char> paired(n, 0);
  int pairs = 0;
  // Twins made as mirror images stay paired (the outline comparison below
  // misses large pieces whose samples fall differently on a wiggly outline).
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[pattern.pieces[i].id] = i;
  for (std::size_t j = 0; j < n; ++j) {
    PatternPiece& twin = pattern.pieces[j];
    const auto it = twin.mirrorOf.empty() ? index.end() : index.find(twin.mirrorOf);
    if (it != index.end() && it->second != j && !paired[it->second] && !paired[j] &&
        isVertexMirror(pattern.pieces[it->second], twin)) {
      paired[it->second] = paired[j] = 1;
      ++pairs;
    } else {
      twin.mirrorOf.clear();
    }
  }
  std::vector<std::vector<Eigen::Vector2d>> shapes(n), mirrored(n);
  std::vector<double> areas(n), perimeters(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Eigen::Vector2d> polygon = outlinePoints(pattern.pieces[i]);
    areas[i] = polygonArea(polygon);
    shapes[i] = resample(polygon, perimeters[i]);
    double unused;
    mirrored[i] = resample(mirroredOutline(polygon), unused);
  }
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

bool isSelfSymmetric(const PatternPiece& piece, double toleranceMm) {
  const std::vector<Eigen::Vector2d> polygon = outlinePoints(piece);
  double unused;
  return bestFit(resample(polygon, unused), resample(mirroredOutline(polygon), unused)) <= toleranceMm;
}

}  // namespace plush
