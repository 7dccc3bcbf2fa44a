// Grain line: the direction on each flat piece that a given model direction
// maps to. Plush has a pile; with the model's down direction the pile strokes
// downward on the finished toy.
#pragma once

#include "pattern/Pattern.h"

namespace plush {

/// The unit 2D direction (piece coordinates) that `axis` (model
/// coordinates, as vertices_3d) maps to on the piece: the area-weighted mean
/// over its triangles of the flattening's differential applied to `axis`
/// projected into the triangle. Where the axis is nearly normal to the whole
/// piece (a foot sole for "down"), the piece's long axis instead.
Eigen::Vector2d grainDirection(const PatternPiece& piece, const Eigen::Vector3d& axis);

/// The signed angle in degrees (counter-clockwise, at most 90 either way,
/// the smallest that does) by which `grain` turns so that `outline` is at
/// most `widthMm` across it, in whole degrees: 0 when it already is. NaN
/// when no turn makes it fit.
double grainTurnToFit(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& grain, double widthMm);

}  // namespace plush
