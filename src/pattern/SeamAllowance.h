// Seam allowance: the cut line is the sew line (a piece's outline) offset
// outward by the allowance, with round joins, by Clipper's polygon offset.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace plush {

/// The outline (counter-clockwise, mm) offset outward by `allowanceMm`
/// (> 0): the outer boundary of the offset region, counter-clockwise. Arcs
/// at convex corners deviate from true circles by at most 0.05 mm.
std::vector<Eigen::Vector2d> offsetOutline(const std::vector<Eigen::Vector2d>& outline, double allowanceMm);

}  // namespace plush
