#include "pattern/NarrowPieces.h"

#include "flatten/PolygonWidth.h"

#include <algorithm>

namespace plush {

std::vector<NarrowPiece> piecesTooNarrowToSew(const Pattern& pattern) {
  const double least = std::max(2.0 * pattern.layout.allowanceMm, kNarrowestSewnMm);
  std::vector<NarrowPiece> out;
  for (const PatternPiece& piece : pattern.pieces) {
    std::vector<Eigen::Vector2d> outline;
    for (int v : piece.outline) outline.push_back(piece.vertices2d[v]);
    const double width = narrowestWidth(outline);
    if (width < least) out.push_back({piece.id, width, piece.areaMm2});
  }
  std::stable_sort(out.begin(), out.end(), [](const NarrowPiece& a, const NarrowPiece& b) { return a.widthMm < b.widthMm; });
  return out;
}

}  // namespace plush
