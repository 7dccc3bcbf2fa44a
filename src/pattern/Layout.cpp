#include "pattern/Layout.h"

#include "flatten/PolygonWidth.h"
#include "mesh/Errors.h"
#include "pattern/GrainLine.h"
#include "pattern/MergeSeams.h"
#include "pattern/MakerMetrics.h"
#include "pattern/MirrorPairs.h"
#include "pattern/Nesting.h"
#include "pattern/Notches.h"
#include "pattern/PieceShape.h"
#include "pattern/SeamAllowance.h"
#include "pattern/SewingOrder.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {

void scalePattern(Pattern& pattern, double factor) {
  pattern.mmPerUnit *= factor;
  pattern.seamLengthMm *= factor;
  for (auto& piece : pattern.pieces) {
    for (auto& p : piece.vertices2d) p *= factor;
    for (auto& p : piece.vertices3d) p *= factor;
    for (auto& p : piece.cutOutline) p *= factor;
  }
  for (auto& seam : pattern.seams) {
    seam.length3d *= factor;
    for (auto& side : seam.sides) side.length2d *= factor;
  }
}

namespace {

double extentAlong(const Pattern& pattern, const Eigen::Vector3d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& piece : pattern.pieces)
    for (const auto& p : piece.vertices3d) lo = std::min(lo, p.dot(axis)), hi = std::max(hi, p.dot(axis));
  return hi > lo ? hi - lo : 0.0;
}

double largestExtent(const Pattern& pattern) {
  double extent = 0.0;
  for (int axis = 0; axis < 3; ++axis) extent = std::max(extent, extentAlong(pattern, Eigen::Vector3d::Unit(axis)));
  return extent;
}

// mm per model unit: the largest extent (or the extent along up) to the
// options' size (height).
double mmPerUnit(double largest, double alongUp, const LayoutOptions& options) {
  const double extent = options.heightMm > 0 ? alongUp : largest;
  return extent > 0 ? (options.heightMm > 0 ? options.heightMm : options.sizeMm) / extent : 1.0;
}

const std::vector<Eigen::Vector2d>& cutOrSew(const PatternPiece& piece, std::vector<Eigen::Vector2d>& sew) {
  if (!piece.cutOutline.empty()) return piece.cutOutline;
  sew = outlinePoints(piece);
  return sew;
}

}  // namespace

double layoutScale(const Pattern& pattern, const LayoutOptions& options) {
  // Size: the largest extent of the model (its bounding box is axis-aligned
  // in input coordinates), or its height along up.
  return mmPerUnit(largestExtent(pattern), extentAlong(pattern, options.up.normalized()), options);
}

double fabricRoomAcross(const std::vector<Eigen::Vector3d>& positions, const LayoutOptions& options) {
  Eigen::AlignedBox3d box;
  const Eigen::Vector3d up = options.up.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : positions) box.extend(p), lo = std::min(lo, p.dot(up)), hi = std::max(hi, p.dot(up));
  if (positions.empty()) return std::numeric_limits<double>::infinity();
  const double largest = box.sizes().maxCoeff();
  const double scale = mmPerUnit(largest, hi - lo, options);
  const double room = options.fabricWidthMm - options.gapMm - 2.0 * options.allowanceMm;
  if (largest * scale > room) return std::numeric_limits<double>::infinity();
  return room / scale;
}

bool fitsAlike(const LayoutOptions& a, const LayoutOptions& b) {
  return a.sizeMm == b.sizeMm && a.heightMm == b.heightMm && a.up == b.up && a.grainAxis == b.grainAxis &&
         a.allowanceMm == b.allowanceMm && a.fabricWidthMm == b.fabricWidthMm && a.gapMm == b.gapMm &&
         a.rotations == b.rotations;
}

bool fitsAcrossFabric(const PatternPiece& piece, double scale, const LayoutOptions& options) {
  std::vector<Eigen::Vector2d> outline = outlinePoints(piece);
  for (auto& p : outline) p *= scale;
  if (options.allowanceMm > 0) outline = offsetOutline(outline, options.allowanceMm);
  const double room = options.fabricWidthMm - options.gapMm;
  if (options.rotations == NestRotations::Fixed)
    return std::isfinite(grainTurnToFit(outline, grainDirection(piece, options.grainAxis), room));
  const int steps = nestRotationSteps(options.rotations);
  for (int k = 0; k < steps; ++k) {
    const double a = 2.0 * M_PI * k / steps;
    if (widthAlong(outline, Eigen::Vector2d(std::cos(a), -std::sin(a))) <= room) return true;  // x after turning by a
  }
  return false;
}

void layoutPattern(Pattern& pattern, const LayoutOptions& options) {
  const double scale = layoutScale(pattern, options);
  if (scale != 1.0) scalePattern(pattern, scale);

  pattern.layout.heightMm = extentAlong(pattern, options.up.normalized());
  pattern.layout.sizeMm = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    pattern.layout.sizeMm = std::max(pattern.layout.sizeMm, extentAlong(pattern, Eigen::Vector3d::Unit(axis)));
  pattern.layout.allowanceMm = options.allowanceMm;
  pattern.layout.notchSpacingMm = options.notchSpacingMm;
  pattern.layout.grainAxis = options.grainAxis.normalized();
  for (auto& piece : pattern.pieces) {
    const std::vector<Eigen::Vector2d> sew = outlinePoints(piece);
    piece.areaMm2 = polygonArea(sew);
    piece.labelAt = deepestPoint(piece);
    piece.grain = grainDirection(piece, options.grainAxis);
    piece.grainTurnDeg = 0.0;
    piece.cutOutline = options.allowanceMm > 0 ? offsetOutline(sew, options.allowanceMm) : std::vector<Eigen::Vector2d>{};
    // A piece wider across its grain than the fabric gets its grain turned
    // by the least angle that lets it fit: a sprawling piece would otherwise
    // leave no layout at all. Its pile then strokes a little off the model's
    // down.
    if (options.rotations != NestRotations::Fixed) continue;
    const double turn = grainTurnToFit(piece.cutOutline.empty() ? sew : piece.cutOutline, piece.grain,
                                       options.fabricWidthMm - options.gapMm);
    if (std::isfinite(turn) && turn != 0) {
      piece.grain = Eigen::Rotation2Dd(turn * M_PI / 180.0) * piece.grain;
      piece.grainTurnDeg = turn;
    }
  }
  mergeConsecutiveSeams(pattern);
  placeNotches(pattern, options.notchSpacingMm);
  findMirrorPairs(pattern, options.mirrorToleranceMm);
  planSewing(pattern, options.up.normalized());
  measureForMaker(pattern, options.mirrorToleranceMm);

  // The fabric: every piece, a mirror pair twice.
  NestOptions nest;
  nest.widthMm = options.fabricWidthMm;
  nest.gapMm = options.gapMm;
  nest.rotations = options.rotations;
  std::vector<std::vector<Eigen::Vector2d>> shapes;
  std::vector<Eigen::Vector2d> scratch;
  for (const auto& piece : pattern.pieces) {
    shapes.push_back(cutOrSew(piece, scratch));
    // The grain arrow turned to point along -y, down the fabric.
    nest.fixedRotationDeg.push_back(-90.0 - std::atan2(piece.grain.y(), piece.grain.x()) * 180.0 / M_PI);
  }
  NestResult fabric;
  try {
    fabric = nestShapes(shapes, nest);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(e.what()) + " (choose a wider --fabric-width or a smaller --size)");
  }
  for (std::size_t i = 0; i < pattern.pieces.size(); ++i) {
    const NestPlacement& p = fabric.placements[i];
    pattern.pieces[i].placement = {0, p.x, p.y, p.rotationDeg};
  }
  pattern.layout.fabricWidthMm = options.fabricWidthMm;
  pattern.layout.fabricLengthMm = fabric.lengthMm;
  pattern.layout.fabricUse = fabric.use;
  pattern.layout.rotations = options.rotations;

  // The paper: one of each mirror pair, on a canvas a whole number of pages
  // wide, about as wide as tall so few pages print empty.
  std::vector<int> printed;
  double area = 0.0, widest = 0.0;
  shapes.clear();
  for (std::size_t i = 0; i < pattern.pieces.size(); ++i) {
    if (!pattern.pieces[i].mirrorOf.empty()) continue;
    printed.push_back(static_cast<int>(i));
    shapes.push_back(cutOrSew(pattern.pieces[i], scratch));
    area += std::abs(polygonArea(shapes.back()));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, ylo = lo, yhi = -lo;
    for (const auto& q : shapes.back()) lo = std::min(lo, q.x()), hi = std::max(hi, q.x()), ylo = std::min(ylo, q.y()), yhi = std::max(yhi, q.y());
    widest = std::max(widest, std::min(hi - lo, yhi - ylo));
  }
  const double pages = std::max(std::ceil((widest + options.gapMm) / options.pageWidthMm),
                                std::round(std::sqrt(1.6 * area) / options.pageWidthMm));
  nest.widthMm = std::max(1.0, pages) * options.pageWidthMm;
  nest.rotations = NestRotations::Quarter;  // paper has no grain: the arrow is drawn on it
  const NestResult paper = nestShapes(shapes, nest);
  for (std::size_t k = 0; k < printed.size(); ++k) {
    const NestPlacement& p = paper.placements[k];
    pattern.pieces[printed[k]].printPlacement = {0, p.x, p.y, p.rotationDeg};
  }
  pattern.layout.printWidthMm = nest.widthMm;
  pattern.layout.printHeightMm = paper.lengthMm;
}

}  // namespace plush
