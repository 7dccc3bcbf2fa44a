#include "pattern/Layout.h"

#include <algorithm>

namespace plush {

void placeInRows(Pattern& pattern, double widthMm, double gapMm) {
  double x = 0.0, y = 0.0, rowHeight = 0.0;
  for (auto& piece : pattern.pieces) {
    // The cut line is what must not overlap on the fabric.
    const auto& extent = piece.cutOutline.empty() ? piece.vertices2d : piece.cutOutline;
    Eigen::Vector2d lo = extent.front(), hi = lo;
    for (const auto& p : extent) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    const Eigen::Vector2d size = hi - lo;
    if (x > 0.0 && x + size.x() > widthMm) {
      x = 0.0;
      y += rowHeight + gapMm;
      rowHeight = 0.0;
    }
    piece.placement = {0, x - lo.x(), y - lo.y(), 0.0};
    x += size.x() + gapMm;
    rowHeight = std::max(rowHeight, size.y());
  }
}

}  // namespace plush
