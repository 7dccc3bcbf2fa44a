// Pieces too narrow to sew: a piece narrower (at its narrowest, across its
// sew outline) than twice its seam allowance has its two allowances meet
// inside it once sewn, and cannot be turned right side out. The removal
// leaves a few (a triangle between three seams, a small part of a small
// model); the CLI names them, so the maker can choose a larger --size.
#pragma once

#include "pattern/Pattern.h"

#include <string>
#include <vector>

namespace plush {

/// Without a seam allowance, pieces narrower than this are still named:
/// nobody cuts fabric finer.
constexpr double kNarrowestSewnMm = 5.0;

struct NarrowPiece {
  std::string id;
  double widthMm = 0.0;  // narrowest width of the sew outline
  double areaMm2 = 0.0;
};

/// The pieces of `pattern` narrower than max(2 * allowance, kNarrowestSewnMm)
/// (the allowance of `pattern.layout`), narrowest first.
std::vector<NarrowPiece> piecesTooNarrowToSew(const Pattern& pattern);

}  // namespace plush
