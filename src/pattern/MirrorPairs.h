// Mirror pairs: pieces that are mirror images of each other (left and right
// arm), so one printed piece is cut twice, once flipped.
#pragma once

#include "pattern/Pattern.h"

namespace plush {

/// Sets `mirrorOf` of the later piece of every mirror pair to the earlier
/// one's id. Two pieces pair when one's sew outline, mirrored, lies within
/// `toleranceMm` of the other's everywhere after the best rotation and shift
/// (outlines resampled at 128 points evenly by arc length; so seams sewn to
/// the stand-in keep their lengths to about that), and their areas agree to 2 %.
/// A piece pairs at most once. A piece whose `mirrorOf` is already set to
/// a piece it is the exact mirror image of (vertex for vertex, as
/// pattern/MirrorPattern makes them) stays paired; any other `mirrorOf` is
/// found again. Returns the number of pairs.
int findMirrorPairs(Pattern& pattern, double toleranceMm);

/// Whether the piece's sew outline, mirrored, lies within `toleranceMm` of
/// itself after the best rotation and shift (as findMirrorPairs pairs two
/// pieces): a piece symmetric about a line, such as a gusset or a sole.
bool isSelfSymmetric(const PatternPiece& piece, double toleranceMm);

}  // namespace plush
