// pattern.pdf: a PatternDrawing as a printable, tiled vector PDF 1.4, written
// by hand (lines, rectangles and base-14 Helvetica text, uncompressed).
// Page 1 is an overview: the title, a 50 mm test square at true size, and the
// whole canvas scaled down with the tile grid over it. Then one page per tile
// at 1:1 (the canvas cut into printable areas, rows top to bottom, columns left
// to right), each with a frame, alignment marks and the names of the tiles to
// tape it to. Then the sewing sheet as text. Same input, same bytes. Every
// notch path is preceded by a content-stream comment "% notch P3 7" (piece,
// notch number), so a notch drawn on two tiles can be counted once.
#pragma once

#include "Choices.h"
#include "pattern/PatternDrawing.h"

#include <string>
#include <vector>

namespace plush {

struct PdfOptions {
  Paper paper = Paper::A4;   // A4 (210 x 297 mm), letter (215.9 x 279.4), A3 (297 x 420) or A0 (841 x 1189); portrait
  double marginMm = 10.0;    // unprintable border on every side of a page
};

struct PdfLayout {
  int columns = 0, rows = 0, pages = 0;  // tile grid and total page count
};

/// The width a page of `options.paper` prints (paper minus both margins), mm;
/// a canvas a whole number of these wide tiles without a sliver column.
double printableWidthMm(const PdfOptions& options);

/// Throws std::invalid_argument for a margin that leaves no printable area.
std::string drawingToPdf(const PatternDrawing& print, const std::vector<std::string>& sewingSheet,
                         const PdfOptions& options, PdfLayout* layout = nullptr);

}  // namespace plush
