// Pieces too narrow to sew: a piece with no place as wide as twice its seam
// allowance (its largest inscribed circle smaller) has its two allowances
// meet everywhere inside it once sewn, and cannot be turned right side out.
// The removal leaves a few (a triangle between three seams, a small part of
// a small model); the CLI and the workbench name them, so the maker can
// choose a larger --size. A piece narrow in one place only (a neck) is not
// named.
#pragma once

#include "pattern/Pattern.h"

#include <cstddef>
#include <string>
#include <vector>

namespace plush {

/// With a seam allowance under half of this (or none), pieces nowhere this
/// wide are still named: nobody cuts fabric finer.
constexpr double kNarrowestSewnMm = 5.0;

struct NarrowPiece {
  std::string id;
  double widestMm = 0.0;  // diameter of the largest circle inside its sew outline (to 0.01 mm)
  double areaMm2 = 0.0;
};

/// How wide a piece of the laid-out `pattern` must be somewhere:
/// max(2 * allowance, kNarrowestSewnMm).
double narrowestSewableMm(const Pattern& pattern);

/// The pieces of the laid-out `pattern` (in mm, with its allowance) nowhere
/// narrowestSewableMm wide, narrowest first.
std::vector<NarrowPiece> piecesTooNarrowToSew(const Pattern& pattern);

/// The entry of piece `id` in `narrow`, or null when that piece is wide enough.
const NarrowPiece* findNarrowPiece(const std::vector<NarrowPiece>& narrow, const std::string& id);

/// One line for a maker, naming up to `named` of `narrow` (from
/// piecesTooNarrowToSew(pattern)): "1 piece is too narrow to sew at this
/// size (nowhere 12.0 mm across, twice the seam allowance): P15 (3.0 mm at
/// its widest, 16 mm^2)". Empty when `narrow` is.
std::string describeNarrowPieces(const Pattern& pattern, const std::vector<NarrowPiece>& narrow, std::size_t named);

}  // namespace plush
