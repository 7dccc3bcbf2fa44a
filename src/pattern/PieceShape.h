// A piece's sew outline as a polygon: its points, area, point-in-polygon,
// and a point well inside it for labels (the label point is what a person
// looks for first, so it must not sit on a seam or outside a bent piece).
#pragma once

#include "pattern/Pattern.h"

#include <vector>

namespace plush {

/// The outline's points in order (counter-clockwise, piece coordinates).
std::vector<Eigen::Vector2d> outlinePoints(const PatternPiece& piece);

/// The closed `polygon` resampled at `count` points evenly spaced by arc
/// length, from its first point on; its perimeter into `perimeter` if given.
std::vector<Eigen::Vector2d> resampledByArcLength(const std::vector<Eigen::Vector2d>& polygon, int count,
                                                  double* perimeter = nullptr);

/// Signed area (positive counter-clockwise).
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);

bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// Distance from `p` to the polygon's boundary.
double distanceToBoundary(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// Of the piece's triangle centroids, the one farthest from the outline
/// (an approximate pole of inaccessibility).
Eigen::Vector2d deepestPoint(const PatternPiece& piece);

}  // namespace plush
