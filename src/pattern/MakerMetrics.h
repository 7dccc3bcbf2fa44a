// The figures a plush maker judges a pattern by (issue 37, DESIGN.md
// "metrics.maker"), computed from the laid-out pattern's sew outlines in
// millimetres, each outline resampled every kMakerResampleMm:
//   Q        isoperimetric quotient 4 pi A / P^2 of a piece (1 for a disk;
//            low for a long strip or a coastline);
//   turning  total absolute turning of the outline over 2 pi (1 for a convex
//            piece; every notch and bay adds);
//   shares   of the pattern's area in pieces that have a mirror twin, and in
//            pieces that are mirror-symmetric themselves;
//   stretch  the fabric's strain along and across the piece's grain that
//            sewing it onto the model asks for (|J g| - 1, J the map from the
//            flat piece to the model), at the 99th percentile by area so one
//            sliver triangle does not speak for the pattern.
#pragma once

#include "pattern/Pattern.h"

#include <string>

namespace plush {

constexpr double kMakerResampleMm = 5.0;

struct PieceMakerFigures {
  double q = 0.0;
  double turning = 0.0;
  bool selfSymmetric = false;
};

/// Q and turning of one piece's sew outline, and whether it is its own
/// mirror image within `mirrorToleranceMm` (as findMirrorPairs pairs two).
PieceMakerFigures pieceMakerFigures(const PatternPiece& piece, double mirrorToleranceMm);

/// The maker metrics of a laid-out pattern (mirror pairs found, narrow
/// pieces known); stores them in pattern.maker.
void measureForMaker(Pattern& pattern, double mirrorToleranceMm);

/// pattern.maker in one line for a person: "maker: 12 pieces in 9
/// drawings, Q 0.31 mean (0.05 least), turning 12.3 mean (40.1 most), ...".
std::string makerSummary(const Pattern& pattern);

}  // namespace plush
