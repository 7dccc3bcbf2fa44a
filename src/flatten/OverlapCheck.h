// Whether a closed polygon (a piece's outline) is simple: no two of its edges
// meet except consecutive edges at their shared corner.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

/// Input: corners in order, closed implicitly. Exact orientation predicates
/// are not needed at pattern scale; collinear overlaps count as crossings.
/// Sorts edges by x so it is near O(n log n) on outlines.
bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);

/// Signed area (positive: counter-clockwise).
double signedArea(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace plush
