// Exact 2D predicates for the pattern checker (tests/support/PatternCheck.h):
// orientation, segment intersection, winding number, polygon simplicity and a
// sweep over many segments. Exact so that the checker never reports (or
// misses) an overlap because of rounding: a pattern that touches itself by
// 1e-15 mm is still a pattern that touches itself.
#pragma once

#include <array>
#include <functional>
#include <vector>

namespace plush::check {

using Point2 = std::array<double, 2>;

/// Sign of the turn a -> b -> c: +1 counter-clockwise, -1 clockwise, 0 collinear.
/// Exact for finite doubles (a filtered estimate, then an exact expansion sum),
/// barring overflow or underflow of the products.
int orient2d(const Point2& a, const Point2& b, const Point2& c);

/// True when the closed segments [p1, p2] and [q1, q2] share at least one point
/// (crossing, touching, or overlapping collinearly). Exact.
bool segmentsIntersect(const Point2& p1, const Point2& p2, const Point2& q1, const Point2& q2);

/// Winding number of the closed polygon (last vertex joined to the first) about
/// p. Exact; meaningful when p is not on the boundary. Nonzero means inside.
int windingNumber(const std::vector<Point2>& polygon, const Point2& p);

/// Signed area (shoelace), positive for a counter-clockwise polygon.
double signedArea(const std::vector<Point2>& polygon);

struct SelfIntersection {
  bool found = false;
  int edgeA = -1, edgeB = -1;  // edge i joins vertex i and vertex i + 1 (mod n)
  Point2 near{0, 0};           // a point of edge A, for messages
};

/// First reason the closed polygon is not simple: two non-adjacent edges share
/// a point, two adjacent edges fold back onto each other, or an edge has zero
/// length (then edgeA == edgeB). Fewer than 3 vertices counts as found (-1, -1).
SelfIntersection findSelfIntersection(const std::vector<Point2>& polygon);

struct Segment {
  Point2 a, b;
  int group = 0;  // e.g. the piece the segment belongs to
  int index = 0;  // e.g. the edge number within its polygon
};

/// Calls `report(i, j)` (i, j: indices into `segments`) for every pair whose
/// bounding boxes overlap, `consider(i, j)` holds and the segments intersect;
/// stops early when `report` returns false. A sweep over x: O(n log n) plus the
/// pairs that overlap in x.
void forEachIntersectingPair(const std::vector<Segment>& segments,
                             const std::function<bool(int, int)>& consider,
                             const std::function<bool(int, int)>& report);

}  // namespace plush::check
