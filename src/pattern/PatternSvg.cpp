#include "pattern/PatternSvg.h"

#include "util/XmlEscape.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace plush {
namespace {

constexpr double kMarginMm = 10.0;

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", std::abs(x) < 5e-4 ? 0.0 : x);
  return buffer;
}


// Inkscape shows a group so marked as a layer of that name.
std::string layer(const char* name) {
  return std::string("inkscape:groupmode=\"layer\" inkscape:label=\"") + name + "\"";
}

struct Group {
  DrawLayer layer;
  const char* id;
  const char* style;
};

}  // namespace

std::string drawingToSvg(const PatternDrawing& drawing) {
  const double width = drawing.widthMm + 2 * kMarginMm, height = drawing.heightMm + 2 * kMarginMm;
  // SVG's y axis points down: flip so the drawing is not mirrored.
  auto x = [&](const Eigen::Vector2d& p) { return number(p.x() + kMarginMm); };
  auto y = [&](const Eigen::Vector2d& p) { return number(drawing.heightMm + kMarginMm - p.y()); };

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"" << number(width) << "mm\" height=\"" << number(height)
      << "mm\" viewBox=\"0 0 " << number(width) << " " << number(height) << "\">\n"
      << "<title>" << xmlEscaped(drawing.title) << "</title>\n"
      << "<rect id=\"fabric\" x=\"" << number(kMarginMm) << "\" y=\"" << number(kMarginMm) << "\" width=\""
      << number(drawing.widthMm) << "\" height=\"" << number(drawing.heightMm)
      << "\" fill=\"none\" stroke=\"#bbbbbb\" stroke-width=\"0.3\"/>\n";
  // With an allowance the sew line is dashed inside the solid cut line.
  bool hasCut = false;
  for (const DrawnPiece& piece : drawing.pieces)
    for (const DrawPath& path : piece.paths) hasCut = hasCut || path.layer == DrawLayer::Cut;
  const Group groups[] = {
      {DrawLayer::Cut, "cut", "fill=\"none\" stroke=\"black\" stroke-width=\"0.4\""},
      {DrawLayer::Sew, "sew",
       hasCut ? "fill=\"none\" stroke=\"black\" stroke-width=\"0.3\" stroke-dasharray=\"2,1\""
              : "fill=\"none\" stroke=\"black\" stroke-width=\"0.4\""},
      {DrawLayer::Notch, "notches", "fill=\"none\" stroke=\"black\" stroke-width=\"0.3\""},
      {DrawLayer::Grain, "grain", "fill=\"none\" stroke=\"black\" stroke-width=\"0.3\""},
      {DrawLayer::Nap, "nap", "fill=\"none\" stroke=\"black\" stroke-width=\"0.3\""},
      {DrawLayer::Internal, "internal", "fill=\"none\" stroke=\"#555555\" stroke-width=\"0.3\" stroke-dasharray=\"1,1\""},
  };
  for (const Group& group : groups) {
    svg << "<g id=\"" << group.id << "\" " << layer(group.id) << " " << group.style << ">\n";
    for (const DrawnPiece& piece : drawing.pieces)
      for (const DrawPath& path : piece.paths) {
        if (path.layer != group.layer) continue;
        svg << "<" << (path.closed ? "polygon" : "polyline") << " data-piece=\"" << piece.id << "\" points=\"";
        for (std::size_t k = 0; k < path.points.size(); ++k)
          svg << (k ? " " : "") << x(path.points[k]) << "," << y(path.points[k]);
        svg << "\"/>\n";
      }
    svg << "</g>\n";
  }
  svg << "<g id=\"labels\" " << layer("labels") << " font-family=\"sans-serif\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\" fill=\"black\">\n";
  for (const DrawnPiece& piece : drawing.pieces)
    for (const DrawText& text : piece.texts) {
      // Capital height is about 0.72 of the font size.
      // translate + rotate rather than rotate(a cx cy): not every renderer reads the latter.
      svg << "<text class=\"" << text.kind << "\" data-piece=\"" << piece.id << "\" transform=\"translate(" << x(text.at)
          << " " << y(text.at) << ")";
      if (std::abs(text.angleDeg) > 1e-9) svg << " rotate(" << number(-text.angleDeg) << ")";
      svg << "\" font-size=\"" << number(text.heightMm / 0.72) << "\"";
      svg << ">" << xmlEscaped(text.text) << "</text>\n";
    }
  svg << "</g>\n</svg>\n";
  return svg.str();
}

}  // namespace plush
