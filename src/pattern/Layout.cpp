#include "pattern/Layout.h"

#include <algorithm>

namespace plush {

void placeInRows(Pattern& pattern, double widthMm, double gapMm) {
  double x = 0.0, y = 0.0, rowHeight = 0.0;
  for (auto& piece : pattern.pieces) {
    Eigen::Vector2d lo = piece.vertices2d.front(), hi = lo;
    for (const auto& p : piece.vertices2d) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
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
