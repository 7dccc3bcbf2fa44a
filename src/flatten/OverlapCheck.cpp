#include "flatten/OverlapCheck.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace plush {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// p, known to be collinear with ab, lies within `tol` of the segment's box.
bool onSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tol) {
  return std::min(a.x(), b.x()) - tol <= p.x() && p.x() <= std::max(a.x(), b.x()) + tol &&
         std::min(a.y(), b.y()) - tol <= p.y() && p.y() <= std::max(a.y(), b.y()) + tol;
}

// Orientations within `eps` of zero count as collinear, so outlines that
// touch themselves up to rounding are caught (a pattern cannot be cut there).
bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d, double eps) {
  auto snap = [eps](double x) { return std::abs(x) <= eps ? 0.0 : x; };
  const double d1 = snap(cross(c, d, a)), d2 = snap(cross(c, d, b)), d3 = snap(cross(a, b, c)),
               d4 = snap(cross(a, b, d));
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const double tol = std::sqrt(eps);
  return (d1 == 0 && onSegment(a, c, d, tol)) || (d2 == 0 && onSegment(b, c, d, tol)) ||
         (d3 == 0 && onSegment(c, a, b, tol)) || (d4 == 0 && onSegment(d, a, b, tol));
}

}  // namespace

bool isSimplePolygon(const std::vector<Eigen::Vector2d>& p) { return !firstSelfCrossing(p); }

std::optional<std::pair<int, int>> firstSelfCrossing(const std::vector<Eigen::Vector2d>& p) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return std::pair<int, int>{0, 0};
  Eigen::Vector2d boxLo = p.front(), boxHi = boxLo;
  for (const auto& q : p) { boxLo = boxLo.cwiseMin(q); boxHi = boxHi.cwiseMax(q); }
  // About 1e-8 of the size as a distance: pattern.json keeps micrometres, so
  // two outline points that far apart may coincide in the file.
  const double eps = 1e-8 * (boxHi - boxLo).squaredNorm();
  const double tol = std::sqrt(eps);
  // Sweep over x: only edges whose x-ranges overlap can meet.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto lo = [&](int e) { return std::min(p[e].x(), p[(e + 1) % n].x()); };
  auto hi = [&](int e) { return std::max(p[e].x(), p[(e + 1) % n].x()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lo(a) < lo(b); });
  for (int i = 0; i < n; ++i) {
    const int e = order[i];
    for (int j = i + 1; j < n && lo(order[j]) <= hi(e) + tol; ++j) {
      const int f = order[j];
      const bool adjacent = (e + 1) % n == f || (f + 1) % n == e;
      const Eigen::Vector2d &a = p[e], &b = p[(e + 1) % n], &c = p[f], &d = p[(f + 1) % n];
      if (adjacent) {
        // Consecutive edges share one corner; they must not fold back onto each other.
        const Eigen::Vector2d& shared = (e + 1) % n == f ? b : a;
        const Eigen::Vector2d& u = (e + 1) % n == f ? a : b;
        const Eigen::Vector2d& w = (e + 1) % n == f ? d : c;
        if (std::abs(cross(shared, u, w)) <= eps && (u - shared).dot(w - shared) > 0) return std::pair<int, int>{e, f};
        continue;
      }
      if (segmentsIntersect(a, b, c, d, eps)) return std::pair<int, int>{e, f};
    }
  }
  return std::nullopt;
}

double signedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q.x() * r.y() - q.y() * r.x();
  }
  return 0.5 * a;
}

}  // namespace plush
