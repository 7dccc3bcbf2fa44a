// Notches: marks on both sides of every seam at the same arc lengths from
// the seam's start, so a sewer matches them up (DESIGN.md section 4,
// "Layout"). Both ends of every side carry one, and so does every
// `spacingMm` of arc length or less in between, evenly.
#pragma once

#include "pattern/Pattern.h"

namespace plush {

/// Fills every seam side's `notches`, `reversed` and `labelAt`. A side is
/// reversed when it runs against the seam's first side in 3D (the two sides
/// of a seam between two counter-clockwise outlines always are). A seam of
/// length L gets notches at k * L / n, k = 0..n, n = ceil(L / spacingMm);
/// `spacingMm` <= 0 gives end notches only.
void placeNotches(Pattern& pattern, double spacingMm);

/// The point at arc length `arc` along a piece's outline from outline index
/// `from` (forward, wrapping), and the outward unit normal there (at a
/// vertex: the mean of its two edges' normals).
struct OutlinePoint {
  Eigen::Vector2d at, outward;
};
OutlinePoint pointOnOutline(const PatternPiece& piece, int from, double arc);

}  // namespace plush
