// pattern.svg: the placed pieces as a 1:1 drawing (1 user unit = 1 mm), for
// printing or a cutter. Groups (DESIGN.md section 5): `cut` (the cut line,
// solid, when there is a seam allowance), `sew` (each piece's outline as
// placed, dashed inside a cut line), `labels` (the piece id at its centre,
// and every seam side's seam id at its middle, so "S7" on one piece is sewn
// to "S7" on another). Notches and the grain line are not drawn yet (issue
// "Pattern sheets").
#pragma once

#include "pattern/Pattern.h"

#include <string>

namespace plush {

std::string patternToSvg(const Pattern& pattern);

}  // namespace plush
