#include "pattern/PieceShape.h"

#include <algorithm>
#include <cmath>

namespace plush {

std::vector<Eigen::Vector2d> outlinePoints(const PatternPiece& piece) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(piece.outline.size());
  for (int v : piece.outline) points.push_back(piece.vertices2d[v]);
  return points;
}

std::vector<Eigen::Vector2d> resampledByArcLength(const std::vector<Eigen::Vector2d>& polygon, int count,
                                                  double* perimeterOut) {
  double perimeter = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) perimeter += (polygon[(k + 1) % polygon.size()] - polygon[k]).norm();
  if (perimeterOut) *perimeterOut = perimeter;
  std::vector<Eigen::Vector2d> out;
  out.reserve(count);
  std::size_t k = 0;
  double walked = 0.0;
  for (int i = 0; i < count; ++i) {
    const double target = perimeter * i / count;
    while (k + 1 < polygon.size() &&
           walked + (polygon[(k + 1) % polygon.size()] - polygon[k]).norm() < target)
      walked += (polygon[(k + 1) % polygon.size()] - polygon[k]).norm(), ++k;
    const Eigen::Vector2d a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    const double len = (b - a).norm();
    out.push_back(len > 0 ? a + (target - walked) / len * (b - a) : a);
  }
  return out;
}

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto& p = polygon[k];
    const auto& q = polygon[(k + 1) % polygon.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double distanceToBoundary(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d a = polygon[k], d = polygon[(k + 1) % polygon.size()] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).squaredNorm());
  }
  return std::sqrt(best);
}

Eigen::Vector2d deepestPoint(const PatternPiece& piece) {
  const std::vector<Eigen::Vector2d> polygon = outlinePoints(piece);
  // At most about 2000 candidates: a label needs no finer search.
  const std::size_t stride = std::max<std::size_t>(1, piece.triangles.size() / 2000);
  Eigen::Vector2d best = polygon.empty() ? Eigen::Vector2d::Zero() : polygon.front();
  double bestDistance = -1.0;
  for (std::size_t t = 0; t < piece.triangles.size(); t += stride) {
    const auto& tri = piece.triangles[t];
    const Eigen::Vector2d c = (piece.vertices2d[tri[0]] + piece.vertices2d[tri[1]] + piece.vertices2d[tri[2]]) / 3.0;
    const double d = distanceToBoundary(polygon, c);
    if (d > bestDistance) bestDistance = d, best = c;
  }
  return best;
}

}  // namespace plush
