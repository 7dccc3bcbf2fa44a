#include "PatternGeometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace plush::check {
namespace {

// Error-free transformations (Shewchuk, "Adaptive precision floating-point
// arithmetic", 1997): s + e == a + b and p + e == a * b exactly.
inline void twoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void twoProduct(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// Sign of the exact determinant. Expanded so that no difference is rounded:
// (bx-ax)(cy-ay) - (by-ay)(cx-ax) = bx cy - bx ay - ax cy - by cx + by ax + ay cx.
int exactOrientSign(const Point2& a, const Point2& b, const Point2& c) {
  const double f[6][2] = {{b[0], c[1]},  {-b[0], a[1]}, {-a[0], c[1]},
                          {-b[1], c[0]}, {b[1], a[0]},  {a[1], c[0]}};
  double expansion[12];
  int n = 0;
  for (const auto& pair : f) {
    double p, e;
    twoProduct(pair[0], pair[1], p, e);
    for (double term : {e, p}) {
      // Grow-Expansion: adding one term keeps the expansion non-overlapping,
      // ordered by increasing magnitude, and exactly equal to the sum.
      double q = term;
      for (int i = 0; i < n; ++i) {
        double s, err;
        twoSum(q, expansion[i], s, err);
        expansion[i] = err;
        q = s;
      }
      expansion[n++] = q;
    }
  }
  for (int i = n - 1; i >= 0; --i)  // the largest nonzero component has the sign
    if (expansion[i] != 0) return expansion[i] > 0 ? 1 : -1;
  return 0;
}

// c lies within the bounding box of [a, b]; with orient2d == 0, on the segment.
bool inBox(const Point2& a, const Point2& b, const Point2& c) {
  return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= c[1] && c[1] <= std::max(a[1], b[1]);
}

// Exact: same sign of a coordinate difference (a comparison, no rounding).
bool sameDirection(const Point2& from, const Point2& a, const Point2& b) {
  for (int k = 0; k < 2; ++k) {
    const double da = a[k] - from[k], db = b[k] - from[k];
    if (da != 0 || db != 0) return (da > 0 && db > 0) || (da < 0 && db < 0);
  }
  return false;
}

}  // namespace

int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double left = (b[0] - a[0]) * (c[1] - a[1]);
  const double right = (b[1] - a[1]) * (c[0] - a[0]);
  const double det = left - right;
  // Shewchuk's ccwerrboundA: beyond it the sign of the rounded value is right.
  const double bound = 3.3306690738754716e-16 * (std::fabs(left) + std::fabs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return exactOrientSign(a, b, c);
}

bool segmentsIntersect(const Point2& p1, const Point2& p2, const Point2& q1, const Point2& q2) {
  const int o1 = orient2d(p1, p2, q1), o2 = orient2d(p1, p2, q2);
  const int o3 = orient2d(q1, q2, p1), o4 = orient2d(q1, q2, p2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && inBox(p1, p2, q1)) || (o2 == 0 && inBox(p1, p2, q2)) ||
         (o3 == 0 && inBox(q1, q2, p1)) || (o4 == 0 && inBox(q1, q2, p2));
}

int windingNumber(const std::vector<Point2>& polygon, const Point2& p) {
  int winding = 0;  // Sunday's crossing rule with the exact orientation
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    if (a[1] <= p[1]) {
      if (b[1] > p[1] && orient2d(a, b, p) > 0) ++winding;
    } else if (b[1] <= p[1] && orient2d(a, b, p) < 0) {
      --winding;
    }
  }
  return winding;
}

double signedArea(const std::vector<Point2>& polygon) {
  double twice = 0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

SelfIntersection findSelfIntersection(const std::vector<Point2>& polygon) {
  SelfIntersection result;
  const int n = static_cast<int>(polygon.size());
  if (n < 3) {
    result.found = true;
    return result;
  }
  auto hit = [&](int i, int j) {
    result = {true, i, j, polygon[i]};
    return result;
  };
  for (int i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    const Point2& c = polygon[(i + 2) % n];
    if (a == b) return hit(i, i);
    // Adjacent edges a-b and b-c always share b; they overlap only when c
    // turns straight back along b -> a.
    if (orient2d(a, b, c) == 0 && sameDirection(b, a, c)) return hit(i, (i + 1) % n);
  }
  if (n == 3) return result;  // every pair of edges is adjacent
  std::vector<Segment> segments(n);
  for (int i = 0; i < n; ++i) segments[i] = {polygon[i], polygon[(i + 1) % n], 0, i};
  auto adjacent = [n](int i, int j) {
    const int d = std::abs(i - j);
    return d == 1 || d == n - 1;
  };
  forEachIntersectingPair(
      segments, [&](int i, int j) { return !adjacent(i, j); },
      [&](int i, int j) {
        hit(std::min(i, j), std::max(i, j));
        return false;
      });
  return result;
}

void forEachIntersectingPair(const std::vector<Segment>& segments,
                             const std::function<bool(int, int)>& consider,
                             const std::function<bool(int, int)>& report) {
  const int n = static_cast<int>(segments.size());
  std::vector<double> minX(n), maxX(n), minY(n), maxY(n);
  for (int i = 0; i < n; ++i) {
    const Segment& s = segments[i];
    minX[i] = std::min(s.a[0], s.b[0]);
    maxX[i] = std::max(s.a[0], s.b[0]);
    minY[i] = std::min(s.a[1], s.b[1]);
    maxY[i] = std::max(s.a[1], s.b[1]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return minX[i] < minX[j]; });
  for (int oi = 0; oi < n; ++oi) {
    const int i = order[oi];
    for (int oj = oi + 1; oj < n && minX[order[oj]] <= maxX[i]; ++oj) {
      const int j = order[oj];
      if (minY[j] > maxY[i] || minY[i] > maxY[j] || !consider(i, j)) continue;
      const Segment &s = segments[i], &t = segments[j];
      if (segmentsIntersect(s.a, s.b, t.a, t.b) && !report(i, j)) return;
    }
  }
}

}  // namespace plush::check
