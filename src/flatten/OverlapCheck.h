// Whether a closed polygon (a piece's outline) is simple: no two of its edges
// meet except consecutive edges at their shared corner.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <utility>
#include <vector>

namespace plush {

/// Input: corners in order, closed implicitly. Exact orientation predicates
/// are not needed at pattern scale; collinear overlaps count as crossings.
/// Sorts edges by x so it is near O(n log n) on outlines.
bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);

/// The first two edges found that meet (edge k runs from corner k to k + 1),
/// or none when the polygon is simple (fewer than 3 corners: edges 0 and 0).
std::optional<std::pair<int, int>> firstSelfCrossing(const std::vector<Eigen::Vector2d>& polygon);

/// Signed area (positive: counter-clockwise).
double signedArea(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace plush
