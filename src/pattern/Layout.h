// Placing pieces on the fabric without overlap. For now rows ("shelves") of
// bounding boxes; nesting (libnest2d) and printer tiling come with the
// pattern-sheet issue.
#pragma once

#include "pattern/Pattern.h"

namespace plush {

/// Sets every piece's placement: rotation 0, rows of at most `widthMm`
/// (a wider piece gets a row of its own), `gapMm` between the boxes of the
/// cut lines (of the outlines when there is no allowance), sheet 0.
void placeInRows(Pattern& pattern, double widthMm, double gapMm);

}  // namespace plush
