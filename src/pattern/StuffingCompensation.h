// Compensation for stuffing (issue 38): the flat pieces changed so that the
// toy sewn from them and stuffed comes closer to the model.
//
// Stuffing stretches the cloth: an edge cut at length l comes out at the
// stuffed length s where the model has m. Cut at l m / s instead, and the
// cloth, stretched about as much again, comes out near m. Each piece is
// flattened again to those lengths (mass-spring from its flat shape; both
// sides of a seam cut to the mean of their wanted lengths along it, so that
// they stay equal and their notches still meet), laid out again, and
// stuffed again. A piece the step would leave uncuttable takes half of it,
// and so do the pieces sewn to it, down to an eighth. The round whose toy is
// closest to the model (mean deviation) is kept, the uncompensated pattern
// included, so compensation never makes the pattern worse by that measure.
#pragma once

#include "pattern/Layout.h"
#include "pattern/Pattern.h"
#include "simulate/Simulate.h"

#include <functional>
#include <string>
#include <vector>

namespace plush {

/// The pattern with every piece's flat shape cut to the lengths that make
/// `stuffed` (the toy `pattern` sews into) meet the model; its layout is not
/// redone. Both sides of every seam get the same length (within 0.1 %);
/// length2d, maxSeamMismatch, stuffingShrink, areaChange (against the 3D
/// area times stuffingShrink) and maxAreaChange are measured anew.
/// `strength[p]` in (0, 1] takes that power of the length ratio on piece p
/// (a part of its step; empty: the whole step everywhere). With
/// `uncuttable`, per piece why it cannot be cut as it came out (a flipped
/// triangle, an outline that crosses itself, a flattening that failed and
/// left it as it was) or ""; without, a failed flattening throws SolverFailure.
Pattern compensatedPieces(const Pattern& pattern, const StuffedToy& stuffed, const std::vector<double>& strength = {},
                          std::vector<std::string>* uncuttable = nullptr);

struct StuffingCompensation {
  Pattern pattern;    // the best round's, laid out
  StuffedToy toy;     // the best round's stuffed toy
  std::vector<StuffedRound> rounds;  // rounds[0]: the pattern as given
  int best = 0;       // index into rounds
  std::string stoppedBecause;  // a round that could not keep the pieces sewable, or ""
};

/// Up to `rounds` rounds of compensation of `pattern` (laid out with
/// `layout`), each stuffed with `fabric` at `pressurePa`. `onRound` (may be
/// empty) hears of each round as it ends: its number and figures.
StuffingCompensation compensateForStuffing(const Pattern& pattern, const std::string& source, const Fabric& fabric,
                                           double pressurePa, int rounds, const LayoutOptions& layout,
                                           const SolveOptions& solve = {},
                                           const std::function<void(int, const StuffedRound&)>& onRound = {});

}  // namespace plush
