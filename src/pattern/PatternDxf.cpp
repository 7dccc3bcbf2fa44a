#include "pattern/PatternDxf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <utility>

namespace plush {
namespace {

// Fixed digits and no "-0.000": the same drawing gives the same bytes.
std::string num(double x) {
  if (!std::isfinite(x) || std::abs(x) < 5e-4) x = 0;
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.3f", x);
  return buffer;
}

// Group code / value pairs, one per line each, as DXF wants them.
struct Dxf {
  std::string s;
  void pair(int code, const std::string& value) { s += std::to_string(code) + "\n" + value + "\n"; }
  void pair(int code, int value) { pair(code, std::to_string(value)); }
  void point(int code, const Eigen::Vector2d& p) {
    pair(code, num(p.x()));
    pair(code + 10, num(p.y()));
    pair(code + 20, num(0));
  }
  void line(const std::string& layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    pair(0, "LINE");
    pair(8, layer);
    point(10, a);
    point(11, b);
  }
  void polyline(const std::string& layer, const std::vector<Eigen::Vector2d>& points, bool closed) {
    pair(0, "POLYLINE");
    pair(8, layer);
    pair(66, 1);  // vertices follow
    point(10, Eigen::Vector2d::Zero());
    pair(70, closed ? 1 : 0);
    for (const auto& p : points) {
      pair(0, "VERTEX");
      pair(8, layer);
      point(10, p);
    }
    pair(0, "SEQEND");
    pair(8, layer);
  }
  // Open paths as one LINE per segment: what cutters expect for notches and grain lines.
  void segments(const std::string& layer, const DrawPath& path) {
    const std::size_t n = path.points.size();
    for (std::size_t k = 0; k + 1 < n; ++k) line(layer, path.points[k], path.points[k + 1]);
    if (path.closed && n > 2) line(layer, path.points[n - 1], path.points[0]);
  }
  // Centred on `at` both ways (72 = 1 centre, 73 = 2 middle), so 11/21 is the point that counts.
  void text(const Eigen::Vector2d& at, double height, double angleDeg, const std::string& t) {
    std::string clean;
    for (unsigned char ch : t) clean += ch < 32 ? ' ' : static_cast<char>(ch);
    pair(0, "TEXT");
    pair(8, "15");
    point(10, at);
    pair(40, num(height));
    pair(1, clean);
    pair(50, num(angleDeg));
    pair(72, 1);
    point(11, at);
    pair(73, 2);
  }
};

// "cut 2, one mirrored" -> 2; anything else that is not "cut N" -> 1.
int quantityOf(const std::string& text) {
  std::string lower;
  for (char ch : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower.rfind("cut ", 0) != 0) return 1;
  std::size_t k = 4;
  int n = 0;
  while (k < lower.size() && std::isdigit(static_cast<unsigned char>(lower[k])) && n < 100000)
    n = 10 * n + (lower[k++] - '0');
  return n > 0 ? n : 1;
}

void pieceBlock(Dxf& dxf, const DrawnPiece& piece) {
  dxf.pair(0, "BLOCK");
  dxf.pair(8, "0");
  dxf.pair(2, piece.id);
  dxf.pair(70, 0);
  dxf.point(10, Eigen::Vector2d::Zero());
  dxf.pair(3, piece.id);
  const bool hasCut = std::any_of(piece.paths.begin(), piece.paths.end(),
                                  [](const DrawPath& p) { return p.layer == DrawLayer::Cut; });
  for (const auto& path : piece.paths) {
    if (path.points.size() < 2) continue;
    switch (path.layer) {
      case DrawLayer::Cut: dxf.polyline("1", path.points, path.closed); break;
      case DrawLayer::Sew:
        // Without a seam allowance the sew line is also what the cutter cuts.
        if (!hasCut) dxf.polyline("1", path.points, path.closed);
        dxf.polyline("14", path.points, path.closed);
        break;
      case DrawLayer::Notch: dxf.segments("4", path); break;
      case DrawLayer::Grain:
      case DrawLayer::Nap: dxf.segments("7", path); break;
      case DrawLayer::Internal:
        if (path.closed || path.points.size() > 2)
          dxf.polyline("8", path.points, path.closed);
        else
          dxf.segments("8", path);
        break;
    }
  }
  for (const auto& t : piece.texts) dxf.text(t.at, t.heightMm, t.angleDeg, t.text);

  // The ASTM annotations, under the labels stacked in the middle (seam and grain labels sit elsewhere).
  double below = 0.5 * (piece.lo.y() + piece.hi.y());
  double x = 0.5 * (piece.lo.x() + piece.hi.x());
  int quantity = 1;
  for (const auto& t : piece.texts) {
    if (t.kind != "seam" && t.kind != "grain") below = std::min(below, t.at.y() - t.heightMm);
    if (t.kind == "quantity") quantity = quantityOf(t.text);
    if (t.kind == "piece") x = t.at.x();
  }
  dxf.text({x, below - 2}, 2, 0, "Piece Name: " + piece.id);
  if (std::any_of(piece.texts.begin(), piece.texts.end(),
                  [](const DrawText& t) { return t.kind == "quantity"; }))
    dxf.text({x, below - 5}, 2, 0, "Quantity: " + std::to_string(quantity));
  dxf.pair(0, "ENDBLK");
  dxf.pair(8, "0");
}

}  // namespace

std::string drawingToDxf(const PatternDrawing& drawing) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& piece : drawing.pieces)
    for (const auto& path : piece.paths)
      for (const auto& p : path.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!(lo.x() <= hi.x())) lo = hi = Eigen::Vector2d::Zero();

  Dxf dxf;
  dxf.pair(999, "PlushLab pattern, units mm");
  dxf.pair(0, "SECTION");
  dxf.pair(2, "HEADER");
  dxf.pair(9, "$ACADVER");
  dxf.pair(1, "AC1009");
  dxf.pair(9, "$INSUNITS");  // R12 readers ignore it; later ones learn "millimetres"
  dxf.pair(70, 4);
  dxf.pair(9, "$EXTMIN");
  dxf.point(10, lo);
  dxf.pair(9, "$EXTMAX");
  dxf.point(10, hi);
  dxf.pair(0, "ENDSEC");

  dxf.pair(0, "SECTION");
  dxf.pair(2, "TABLES");
  dxf.pair(0, "TABLE");
  dxf.pair(2, "LTYPE");
  dxf.pair(70, 1);
  dxf.pair(0, "LTYPE");
  dxf.pair(2, "CONTINUOUS");
  dxf.pair(70, 0);
  dxf.pair(3, "Solid line");
  dxf.pair(72, 65);
  dxf.pair(73, 0);
  dxf.pair(40, num(0));
  dxf.pair(0, "ENDTAB");
  // Layer 0 holds the blocks and inserts; the others are ASTM D6673's, with their usual colours.
  const std::pair<const char*, int> layers[] = {{"0", 7}, {"1", 7},  {"4", 1}, {"7", 3},
                                                {"8", 5}, {"14", 2}, {"15", 4}};
  dxf.pair(0, "TABLE");
  dxf.pair(2, "LAYER");
  dxf.pair(70, static_cast<int>(std::size(layers)));
  for (const auto& [name, colour] : layers) {
    dxf.pair(0, "LAYER");
    dxf.pair(2, name);
    dxf.pair(70, 0);
    dxf.pair(62, colour);
    dxf.pair(6, "CONTINUOUS");
  }
  dxf.pair(0, "ENDTAB");
  dxf.pair(0, "ENDSEC");

  dxf.pair(0, "SECTION");
  dxf.pair(2, "BLOCKS");
  for (const auto& piece : drawing.pieces) pieceBlock(dxf, piece);
  dxf.pair(0, "ENDSEC");

  dxf.pair(0, "SECTION");
  dxf.pair(2, "ENTITIES");
  for (const auto& piece : drawing.pieces) {
    dxf.pair(0, "INSERT");
    dxf.pair(8, "0");
    dxf.pair(2, piece.id);
    dxf.point(10, Eigen::Vector2d::Zero());
    dxf.pair(41, num(1));
    dxf.pair(42, num(1));
    dxf.pair(43, num(1));
    dxf.pair(50, num(0));
  }
  dxf.pair(0, "ENDSEC");
  dxf.pair(0, "EOF");
  return dxf.s;
}

}  // namespace plush
