// pattern.svg: a drawing at 1:1, 1 user unit = 1 mm (pattern.svg is the
// fabric drawing: every piece where nesting put it, for a cutter or a
// plotter). Groups (DESIGN.md section 5): `cut` (solid), `sew` (dashed inside a cut line),
// `notches`, `grain`, `internal` (dart centre lines to slit, the stuffing
// opening), `labels` (piece names, quantities, areas, and every seam side's
// seam name, so "S7" on one piece is sewn to "S7" on another). Each piece's
// paths carry data-piece="P3".
#pragma once

#include "pattern/PatternDrawing.h"

#include <string>

namespace plush {

std::string drawingToSvg(const PatternDrawing& drawing);

}  // namespace plush
