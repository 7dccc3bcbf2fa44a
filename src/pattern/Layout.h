// Layout: the flat pieces made into a pattern a person sews (DESIGN.md
// section 4, "Layout"): scaled to the toy's size, seam allowance, notches,
// grain lines, label points, mirror pairs, the sewing order, and nesting on
// the fabric and on the paper canvas.
#pragma once

#include "pattern/Nesting.h"
#include "pattern/Pattern.h"

namespace plush {

struct LayoutOptions {
  double sizeMm = 300.0;                              // largest extent of the sewn toy
  double heightMm = 0.0;                              // > 0: the toy's height along `up` instead
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();      // model up (input coordinates)
  Eigen::Vector3d grainAxis = -Eigen::Vector3d::UnitY();  // grain arrows follow this model direction
  double allowanceMm = 6.0;                           // 0: no cut line
  double notchSpacingMm = 40.0;
  double fabricWidthMm = 1100.0;
  double gapMm = 3.0;                                 // between cut lines on the fabric and the paper
  // On the fabric: Fixed turns every piece so its grain arrow points down the
  // fabric's length (a pile runs one way); Quarter and Free for fabric without one.
  NestRotations rotations = NestRotations::Fixed;
  double pageWidthMm = 190.0;                         // printable width of a page (A4 minus margins)
  double mirrorToleranceMm = 1.5;                     // largest outline deviation of a mirror pair
};

/// `pattern` as assembled (pieces at any scale); throws InvalidInput when a
/// piece does not fit across the fabric.
void layoutPattern(Pattern& pattern, const LayoutOptions& options);

/// The factor layoutPattern scales `pattern` by: its largest extent (or its
/// height along up) to options.sizeMm (heightMm).
double layoutScale(const Pattern& pattern, const LayoutOptions& options);

/// Whether `piece`, scaled by `scale`, fits across the fabric as
/// layoutPattern lays it: with its allowance, in a grain turn that fits
/// (Fixed) or in one of the nesting's rotations. layoutPattern refuses a
/// pattern with a piece that does not; the flattening cuts it first.
bool fitsAcrossFabric(const PatternPiece& piece, double scale, const LayoutOptions& options);

/// The narrowest width (in the units of `positions`, the model's points) a
/// flat piece of the model may have to fit across the fabric once laid out
/// at the options' size, with its allowance and the gap. Infinite when the
/// fabric does not take the toy's largest extent across: a piece too wide
/// for it is the user's setting (layoutPattern refuses it), not a piece to cut.
double fabricRoomAcross(const std::vector<Eigen::Vector3d>& positions, const LayoutOptions& options);

/// Whether a piece fits across the fabric alike under both (the same size,
/// up, grain, allowance, fabric width, gap and rotations).
bool fitsAlike(const LayoutOptions& a, const LayoutOptions& b);

/// Multiplies every length of the pattern by `factor` (outlines, 3D
/// positions, seam lengths, mm_per_unit).
void scalePattern(Pattern& pattern, double factor);

}  // namespace plush
