#include "pattern/PatternPdf.h"

#include "pattern/PdfFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace plush {
namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;
constexpr double kCapHeight = 0.72;                   // Helvetica's capital height, in em
constexpr double kSheetFontMm = 10.0 / kPointsPerMm;  // the sewing sheet's 10 pt
const char* const kEmDash = "\x97";                   // WinAnsiEncoding

// Helvetica advance widths (AFM, 1/1000 em) of WinAnsi codes 32..126.
const int kHelvetica[95] = {
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667, 611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584};

double textWidth(const std::string& utf8, double fontMm) {
  double w = 0;
  for (unsigned char ch : winAnsi(utf8)) w += ch >= 32 && ch <= 126 ? kHelvetica[ch - 32] : ch == 0x97 ? 1000 : 556;
  return w * fontMm / 1000.0;
}

// Fixed digits and no "-0.000", so the same drawing gives the same bytes.
std::string num(double x, int digits = 3) {
  if (!std::isfinite(x)) x = 0;
  if (std::abs(x) < 0.5 * std::pow(10.0, -digits)) x = 0;
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}


// "A".."Z", "AA", ...: spreadsheet row names.
std::string rowName(int r) {
  std::string s;
  for (int n = r + 1; n > 0; n = (n - 1) / 26) s.insert(s.begin(), static_cast<char>('A' + (n - 1) % 26));
  return s;
}

// One page's content stream, built operator by operator.
struct Content {
  std::string s;
  std::string style;  // the last line style set, so that it is not repeated for every path

  void op(const std::string& o) { s += o + "\n"; }
  void lineStyle(const std::string& st) {
    if (st != style) op(st), style = st;
  }
  void path(const std::vector<Eigen::Vector2d>& points, bool closed) {
    if (points.size() < 2) return;
    for (std::size_t k = 0; k < points.size(); ++k)
      s += num(points[k].x()) + " " + num(points[k].y()) + (k ? " l\n" : " m\n");
    op(closed ? "h S" : "S");
  }
  // Text whose baseline starts at `start`, in the current colour.
  void text(const Eigen::Vector2d& start, double fontMm, double angleDeg, const std::string& t) {
    const double a = angleDeg * M_PI / 180.0, c = std::cos(a), sn = std::sin(a);
    op("BT /F1 " + num(fontMm) + " Tf " + num(c, 4) + " " + num(sn, 4) + " " + num(-sn, 4) + " " + num(c, 4) +
       " " + num(start.x()) + " " + num(start.y()) + " Tm " + pdfString(winAnsi(t)) + " Tj ET");
  }
  // Text centred (both ways) on `centre`, sized by its capital height.
  void centredText(const Eigen::Vector2d& centre, double capMm, double angleDeg, const std::string& t) {
    const double font = capMm / kCapHeight, w = textWidth(t, font);
    const double a = angleDeg * M_PI / 180.0;
    const Eigen::Vector2d offset(-w / 2, -capMm / 2);
    const Eigen::Vector2d rotated(std::cos(a) * offset.x() - std::sin(a) * offset.y(),
                                  std::sin(a) * offset.x() + std::cos(a) * offset.y());
    text(centre + rotated, font, angleDeg, t);
  }
  // Left-aligned text shrunk, if needed, to fit `width`.
  void fittedText(const Eigen::Vector2d& start, double fontMm, double width, const std::string& t) {
    const double w = textWidth(t, fontMm);
    text(start, w > width && w > 0 ? fontMm * width / w : fontMm, 0, t);
  }
};

struct PaperSize {
  double widthMm, heightMm;
};

PaperSize paperSize(Paper paper) {
  switch (paper) {
    case Paper::Letter: return {215.9, 279.4};
    case Paper::A3: return {297.0, 420.0};
    case Paper::A0: return {841.0, 1189.0};
    case Paper::A4: break;
  }
  return {210.0, 297.0};
}

// The page geometry and the tile grid over the canvas (all mm).
struct Grid {
  double pageW, pageH, margin, printW, printH, canvasTop;
  int columns, rows;
  // Canvas coordinates of tile (r, c)'s lower left corner: row 0 holds the top of the canvas.
  Eigen::Vector2d origin(int r, int c) const { return {c * printW, canvasTop - (r + 1) * printH}; }
  int pageOf(int r, int c) const { return 2 + r * columns + c; }
  std::string name(int r, int c) const { return rowName(r) + std::to_string(c + 1); }
};

bool hasCut(const DrawnPiece& piece) {
  return std::any_of(piece.paths.begin(), piece.paths.end(),
                     [](const DrawPath& p) { return p.layer == DrawLayer::Cut; });
}

std::string styleOf(DrawLayer layer, bool pieceHasCut) {
  switch (layer) {
    case DrawLayer::Cut: return "0 G 0.4 w [] 0 d";
    case DrawLayer::Sew: return pieceHasCut ? "0 G 0.3 w [2 1] 0 d" : "0 G 0.3 w [] 0 d";
    case DrawLayer::Notch:
    case DrawLayer::Grain:
    case DrawLayer::Nap: return "0 G 0.3 w [] 0 d";
    case DrawLayer::Internal: return "0.5 G 0.3 w [2 1] 0 d";
  }
  return "0 G 0.3 w [] 0 d";
}

// The drawing at 1:1 in canvas mm; only what may reach the window [lo, hi] is written.
void drawPieces(Content& out, const PatternDrawing& d, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  auto reaches = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() <= hi.x() + 1 && b.x() >= lo.x() - 1 && a.y() <= hi.y() + 1 && b.y() >= lo.y() - 1;
  };
  for (const auto& piece : d.pieces) {
    const bool cut = hasCut(piece);
    int notch = 0;
    for (const auto& path : piece.paths) {
      if (path.points.empty()) continue;
      // A notch on two tiles is one notch: a comment names it, so a reader can count.
      if (path.layer == DrawLayer::Notch) ++notch;
      Eigen::Vector2d a = path.points[0], b = a;
      for (const auto& p : path.points) a = a.cwiseMin(p), b = b.cwiseMax(p);
      if (!reaches(a, b)) continue;
      if (path.layer == DrawLayer::Notch) out.op("% notch " + piece.id + " " + std::to_string(notch));
      out.lineStyle(styleOf(path.layer, cut));
      out.path(path.points, path.closed);
    }
    for (const auto& t : piece.texts) {
      const double r = textWidth(t.text, t.heightMm / kCapHeight) / 2 + t.heightMm;
      const Eigen::Vector2d half = Eigen::Vector2d::Constant(r);
      if (reaches(t.at - half, t.at + half)) out.centredText(t.at, t.heightMm, t.angleDeg, t.text);
    }
  }
}

void overviewPage(Content& out, const PatternDrawing& d, const Grid& g, int pages) {
  const double m = g.margin, top = g.pageH - m;
  out.op("0 g");
  out.text({m + 5, g.pageH - m / 2 - 1.25}, 2.5 / kCapHeight, 0,
           "Page 1 of " + std::to_string(pages) + " " + kEmDash + " overview");
  const std::string title = d.title.empty() ? "Plush pattern" : d.title;
  out.fittedText({m, top - 5}, 5.5, g.printW, title);
  out.fittedText({m, top - 12}, kSheetFontMm, g.printW,
                 "Print at 100 % (no 'fit to page'). The square below must measure 50 mm.");

  // The overview's scale: the whole tile grid in the area below the test square.
  const double areaTop = top - 76, areaH = areaTop - m;
  const double gridW = g.columns * g.printW, gridH = g.rows * g.printH;
  const double s = std::min({g.printW / gridW, areaH / gridH, 1.0});
  char ratio[64];
  std::snprintf(ratio, sizeof ratio, "%.1f", 1.0 / s);
  out.fittedText({m, top - 17}, kSheetFontMm, g.printW,
                 "Overview below at about 1:" + std::string(ratio) +
                     ", not to scale. Tiles: " + std::to_string(g.columns) + " x " + std::to_string(g.rows) +
                     " pages (" + std::to_string(g.columns) + " columns, " + std::to_string(g.rows) +
                     " rows), " + std::to_string(pages) + " pages in all.");

  // The test square at true size: the one thing on this page that is 1:1.
  const double sq = top - 72;
  out.op("0 G 0.3 w [] 0 d");
  out.op(num(m) + " " + num(sq) + " 50 50 re S");
  out.centredText({m + 25, sq + 25}, 5, 0, "50 mm");
  const char* legend[] = {"Solid line: cut line, cut along it.",
                          "Dashed line inside it: sew line; between them is the seam allowance.",
                          "V marks and slits: notches, match them when pinning.",
                          "Arrow: grain line, along the selvage; chevrons on it: the pile (nap) runs their way.",
                          "Trim each page at its frame on one side, lay it on its neighbour's frame",
                          "so the half diamonds meet, and tape. Row A is the top row."};
  for (int k = 0; k < 6; ++k)
    out.fittedText({m + 56, sq + 45 - 6.5 * k}, kSheetFontMm, g.printW - 56, legend[k]);

  // Canvas to page: the grid's top left corner at the area's top left, centred across.
  const double ox = m + (g.printW - gridW * s) / 2, oy = areaTop - s * g.canvasTop;
  out.op("q " + num(s, 6) + " 0 0 " + num(s, 6) + " " + num(ox) + " " + num(oy) + " cm");
  out.op("0.55 g");
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      const Eigen::Vector2d centre = g.origin(r, c) + Eigen::Vector2d(g.printW, g.printH) / 2;
      const double cap = std::min(0.15 * g.printH * s, 8.0) / s;
      out.centredText(centre + Eigen::Vector2d(0, 0.7 * cap), cap, 0, std::to_string(g.pageOf(r, c)));
      out.centredText(centre - Eigen::Vector2d(0, 0.7 * cap), 0.6 * cap, 0, g.name(r, c));
    }
  out.op("0 G 0 g " + num(0.2 / s) + " w [] 0 d");
  for (const auto& piece : d.pieces) {
    const bool cut = hasCut(piece);
    for (const auto& path : piece.paths)
      if (path.layer == DrawLayer::Cut || (path.layer == DrawLayer::Sew && !cut))
        out.path(path.points, path.closed);
    for (const auto& t : piece.texts)
      if (t.kind == "piece") out.centredText(t.at, 2.5 / s, 0, t.text);
  }
  out.op("0.4 G " + num(0.3 / s) + " w");
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      const Eigen::Vector2d o = g.origin(r, c);
      out.op(num(o.x()) + " " + num(o.y()) + " " + num(g.printW) + " " + num(g.printH) + " re S");
    }
  out.op("Q");
}

void tilePage(Content& out, const PatternDrawing& d, const Grid& g, int r, int c, int pages) {
  const double m = g.margin, pw = g.printW, ph = g.printH;
  const Eigen::Vector2d o = g.origin(r, c);
  // Clip to the printable area, then shift canvas mm so that this tile lands on it.
  out.op("q " + num(m) + " " + num(m) + " " + num(pw) + " " + num(ph) + " re W n");
  out.op("1 0 0 1 " + num(m - o.x()) + " " + num(m - o.y()) + " cm");
  out.op("0 g 1 j");
  drawPieces(out, d, o, o + Eigen::Vector2d(pw, ph));
  out.op("Q");
  out.style.clear();

  out.op("0 G 0 g 0.1 w [] 0 d");
  out.op(num(m) + " " + num(m) + " " + num(pw) + " " + num(ph) + " re S");
  // Corner crosses, and at each edge with a neighbour a half diamond that meets the neighbour's.
  out.op("0.2 w");
  for (double x : {m, m + pw})
    for (double y : {m, m + ph})
      out.op(num(x - 4) + " " + num(y) + " m " + num(x + 4) + " " + num(y) + " l " + num(x) + " " +
             num(y - 4) + " m " + num(x) + " " + num(y + 4) + " l S");
  struct Side {
    int dr, dc;
    const char* word;
    Eigen::Vector2d mid, inward;
  };
  const Side sides[] = {{0, -1, "left", {m, m + ph / 2}, {1, 0}},
                        {0, 1, "right", {m + pw, m + ph / 2}, {-1, 0}},
                        {-1, 0, "above", {m + pw / 2, m + ph}, {0, -1}},
                        {1, 0, "below", {m + pw / 2, m}, {0, 1}}};
  std::string neighbours;
  for (const auto& side : sides) {
    const int nr = r + side.dr, nc = c + side.dc;
    if (nr < 0 || nc < 0 || nr >= g.rows || nc >= g.columns) continue;
    const Eigen::Vector2d along(-side.inward.y(), side.inward.x());
    const Eigen::Vector2d a = side.mid + 5 * along, b = side.mid - 5 * along,
                          tip = side.mid + 5 * side.inward;
    out.op(num(a.x()) + " " + num(a.y()) + " m " + num(b.x()) + " " + num(b.y()) + " l " + num(tip.x()) +
           " " + num(tip.y()) + " l f");
    out.centredText(side.mid + 10 * side.inward, 2.5, 0, g.name(nr, nc));
    neighbours += (neighbours.empty() ? "" : ", ") + std::string(side.word) + ": " + g.name(nr, nc);
  }
  const double cap = 2.5, font = cap / kCapHeight;
  const std::string header = "Page " + std::to_string(g.pageOf(r, c)) + " of " + std::to_string(pages) +
                             ", row " + rowName(r) + " column " + std::to_string(c + 1) + " " + kEmDash +
                             " tape to: " + (neighbours.empty() ? "nothing (single page)" : neighbours);
  // Clear of the corner crosses' arms.
  out.fittedText({m + 5, g.pageH - m / 2 - cap / 2}, font, pw - 10, header);
  out.fittedText({m + 5, m / 2 - cap / 2}, font, pw - 10,
                 "1:1, 1 mm = 1 mm. Tile " + g.name(r, c) + ". Check the 50 mm square on page 1 first.");
}

// The sheet's lines, long ones broken at spaces to fit `width`.
std::vector<std::string> wrapLines(const std::vector<std::string>& lines, double fontMm, double width) {
  std::vector<std::string> out;
  for (std::string rest : lines) {
    while (textWidth(rest, fontMm) > width) {
      std::size_t fit = 1;
      while (fit < rest.size() && textWidth(rest.substr(0, fit + 1), fontMm) <= width) ++fit;
      while (fit > 1 && fit < rest.size() && (static_cast<unsigned char>(rest[fit]) >> 6) == 2) --fit;  // not inside a UTF-8 character
      const std::size_t space = rest.rfind(' ', fit);
      const std::size_t cut = space != std::string::npos && space > 0 ? space : fit;
      out.push_back(rest.substr(0, cut));
      rest = rest.substr(std::min(rest.find_first_not_of(' ', cut), rest.size()));
    }
    out.push_back(rest);
  }
  return out;
}

std::string assemble(const std::vector<std::string>& contents, const Grid& g, const std::string& title) {
  PdfFile file(g.pageW * kPointsPerMm, g.pageH * kPointsPerMm);
  for (const std::string& content : contents) file.addPage(content);
  return file.bytes(title);
}

}  // namespace

double printableWidthMm(const PdfOptions& options) {
  return paperSize(options.paper).widthMm - 2.0 * options.marginMm;
}

std::string drawingToPdf(const PatternDrawing& print, const std::vector<std::string>& sewingSheet,
                         const PdfOptions& options, PdfLayout* layout) {
  const PaperSize paper = paperSize(options.paper);
  const double m = options.marginMm;
  if (!(m >= 0) || paper.widthMm - 2 * m < 60 || paper.heightMm - 2 * m < 100)
    throw std::invalid_argument("drawingToPdf: the margin leaves too little printable area");
  Grid g{paper.widthMm,          paper.heightMm, m, paper.widthMm - 2 * m,
         paper.heightMm - 2 * m, print.heightMm, 1, 1};
  // A hair of tolerance so that a canvas exactly one tile wide needs no second, empty column.
  g.columns = std::max(1, static_cast<int>(std::ceil(print.widthMm / g.printW - 1e-9)));
  g.rows = std::max(1, static_cast<int>(std::ceil(print.heightMm / g.printH - 1e-9)));

  const std::vector<std::string> sheet = wrapLines(sewingSheet, kSheetFontMm, g.printW);
  const double leading = 1.2 * kSheetFontMm;
  const int perPage = std::max(1, static_cast<int>(std::floor(g.printH / leading)));
  const int sheetPages = sewingSheet.empty() ? 0 : (static_cast<int>(sheet.size()) + perPage - 1) / perPage;
  const int pages = 1 + g.columns * g.rows + sheetPages;

  // Every page draws in mm: the first operator scales points to millimetres.
  const std::string toMm = "q " + num(kPointsPerMm, 9) + " 0 0 " + num(kPointsPerMm, 9) + " 0 0 cm";
  std::vector<std::string> contents;
  Content overview;
  overview.op(toMm);
  overviewPage(overview, print, g, pages);
  overview.op("Q");
  contents.push_back(overview.s);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      Content tile;
      tile.op(toMm);
      tilePage(tile, print, g, r, c, pages);
      tile.op("Q");
      contents.push_back(tile.s);
    }
  for (int k = 0; k < sheetPages; ++k) {
    Content page;
    page.op(toMm);
    page.op("0 g");
    const int page1 = 2 + g.columns * g.rows + k;
    page.text(
        {m + 5, g.pageH - m / 2 - 1.25}, 2.5 / kCapHeight, 0,
        "Page " + std::to_string(page1) + " of " + std::to_string(pages) + " " + kEmDash + " sewing sheet");
    for (int i = 0; i < perPage && k * perPage + i < static_cast<int>(sheet.size()); ++i)
      page.text({m, g.pageH - m - kSheetFontMm - i * leading}, kSheetFontMm, 0, sheet[k * perPage + i]);
    page.op("Q");
    contents.push_back(page.s);
  }
  if (layout) *layout = {g.columns, g.rows, pages};
  return assemble(contents, g, print.title);
}

}  // namespace plush
