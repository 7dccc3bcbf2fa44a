// pattern.dxf: a PatternDrawing as ASCII DXF (R12, AC1009) in the ASTM D6673 /
// AAMA layer convention that garment CAD and cutters read. One BLOCK per
// piece, named by its id, in canvas mm (so each INSERT is at 0,0, scale 1):
// layer 1 the boundary (the cut line, or the sew line when there is no seam
// allowance), 14 the sew line, 4 notches, 7 the grain line, 8 internal lines,
// 15 text (the drawing's labels plus "Piece Name:" and "Quantity:").
#pragma once

#include "pattern/PatternDrawing.h"

#include <string>

namespace plush {

std::string drawingToDxf(const PatternDrawing& drawing);

}  // namespace plush
