// Seams as a sewer sews them: consecutive seams between the same two pieces
// (split only where a seam segment ended at an extreme point) become one,
// so each piece pair is joined by as few labelled, notched seams as possible.
#pragma once

#include "pattern/Pattern.h"

namespace plush {

/// Merges seams of the same type whose sides run on, one after the other,
/// along both pieces' outlines (a dart split at a node becomes one dart,
/// mouth to tip). Seams are renumbered S1, S2, ... in their old order.
/// Returns the number merged away.
int mergeConsecutiveSeams(Pattern& pattern);

}  // namespace plush
