// PolygonWidth: how wide a flat piece is at its narrowest, the least strip
// it fits across in some turn (what decides whether it fits on the fabric).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

/// The least distance between two parallel lines with every point between
/// them (the convex hull's width, found at one of its edges); 0 for fewer
/// than three points or points on a line.
double narrowestWidth(const std::vector<Eigen::Vector2d>& points);

/// The extent of `points` along `direction` (a unit vector): the width of
/// the least strip across it that holds them.
double widthAlong(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& direction);

}  // namespace plush
