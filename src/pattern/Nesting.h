// Nesting: pieces placed on a strip of fabric of a given width so that
// their cut lines never overlap and the strip is as short as it can be
// made, with libnest2d's no-fit-polygon placer.
#pragma once

#include "Choices.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace plush {

/// How many rotations, evenly spaced round the circle, the placer tries
/// (from each shape's start): 1 for Fixed, 4 for Quarter, 24 for Free.
int nestRotationSteps(NestRotations rotations);

struct NestOptions {
  double widthMm = 1100.0;         // fabric width (x); the length (y) is what nesting minimises
  double gapMm = 3.0;              // between any two cut lines
  NestRotations rotations = NestRotations::Quarter;
  std::vector<double> fixedRotationDeg;  // with Fixed: per shape
};

struct NestPlacement {
  double x = 0.0, y = 0.0;         // placed = rotate(point, rotationDeg) + (x, y)
  double rotationDeg = 0.0;
};

struct NestResult {
  std::vector<NestPlacement> placements;  // per shape, same order
  double lengthMm = 0.0;                  // of the strip used, from y = 0
  double use = 0.0;                       // shapes' area / (width * length)
  int unplaced = 0;                       // shapes the placer found no room for, laid in rows past the others
};

/// Places every shape (counter-clockwise polygons, mm) in [0, width] x
/// [0, length], each turned by one of the allowed rotations. Shapes are nested by their convex hulls (libnest2d's
/// Clipper backend computes no-fit polygons of convex shapes only), so
/// placed shapes never overlap. Throws InvalidInput when a shape is wider
/// than the fabric in every allowed rotation, std::invalid_argument when
/// Fixed lacks a rotation per shape.
NestResult nestShapes(const std::vector<std::vector<Eigen::Vector2d>>& shapes, const NestOptions& options);

/// Moves every placed shape that overlaps one before it (in `placements`'
/// order) to rows of its own past the far end (largest y) of the others,
/// `gapMm` apart and from x = 0 across `widthMm`, keeping its rotation.
/// Returns how many it moved. nestShapes runs it on libnest2d's placements,
/// before the strip is moved to y = 0: libnest2d can put two small pieces
/// of a big layout over each other. Shapes flagged in `unplaced` (the
/// placer found no room for them) go to those rows too.
int moveOverlapsApart(const std::vector<std::vector<Eigen::Vector2d>>& shapes, std::vector<NestPlacement>& placements,
                      double widthMm, double gapMm, const std::vector<char>* unplaced = nullptr);

}  // namespace plush
