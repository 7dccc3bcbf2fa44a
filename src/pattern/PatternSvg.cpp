#include "pattern/PatternSvg.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace plush {
namespace {

constexpr double kMarginMm = 10.0;

// A point of a piece where the placement puts it (mm, y up as in pattern.json).
Eigen::Vector2d placed(const PatternPiece& piece, const Eigen::Vector2d& q) {
  const double a = piece.placement.rotationDeg * M_PI / 180.0;
  return {std::cos(a) * q.x() - std::sin(a) * q.y() + piece.placement.x,
          std::sin(a) * q.x() + std::cos(a) * q.y() + piece.placement.y};
}

Eigen::Vector2d placed(const PatternPiece& piece, int v) { return placed(piece, piece.vertices2d[v]); }

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", std::abs(x) < 5e-4 ? 0.0 : x);
  return buffer;
}

}  // namespace

std::string patternToSvg(const Pattern& pattern) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& piece : pattern.pieces) {
    for (int v : piece.outline) lo = lo.cwiseMin(placed(piece, v)), hi = hi.cwiseMax(placed(piece, v));
    for (const auto& q : piece.cutOutline) lo = lo.cwiseMin(placed(piece, q)), hi = hi.cwiseMax(placed(piece, q));
  }
  if (pattern.pieces.empty()) lo = hi = Eigen::Vector2d::Zero();
  lo -= Eigen::Vector2d::Constant(kMarginMm);
  hi += Eigen::Vector2d::Constant(kMarginMm);
  const Eigen::Vector2d size = hi - lo;
  // SVG's y axis points down: flip so the drawing is not mirrored.
  auto x = [&](const Eigen::Vector2d& p) { return number(p.x() - lo.x()); };
  auto y = [&](const Eigen::Vector2d& p) { return number(hi.y() - p.y()); };

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(size.x()) << "mm\" height=\""
      << number(size.y()) << "mm\" viewBox=\"0 0 " << number(size.x()) << " " << number(size.y()) << "\">\n"
      << "<title>" << pattern.meshName << ": " << pattern.pieces.size() << " pieces, 1 unit = 1 mm</title>\n";
  auto polygon = [&](const PatternPiece& piece, const std::vector<Eigen::Vector2d>& points) {
    svg << "<polygon id=\"" << piece.id << "\" points=\"";
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d p = placed(piece, points[k]);
      svg << (k ? " " : "") << x(p) << "," << y(p);
    }
    svg << "\"/>\n";
  };
  svg << "<g id=\"cut\" fill=\"none\" stroke=\"black\" stroke-width=\"0.4\">\n";
  for (const auto& piece : pattern.pieces)
    if (!piece.cutOutline.empty()) polygon(piece, piece.cutOutline);
  svg << "</g>\n";
  // With an allowance the sew line is dashed inside the solid cut line.
  const bool dashed = std::any_of(pattern.pieces.begin(), pattern.pieces.end(),
                                  [](const PatternPiece& p) { return !p.cutOutline.empty(); });
  svg << "<g id=\"sew\" fill=\"none\" stroke=\"black\" stroke-width=\"0.3\""
      << (dashed ? " stroke-dasharray=\"2,1\"" : "") << ">\n";
  for (const auto& piece : pattern.pieces) {
    std::vector<Eigen::Vector2d> sew;
    for (int v : piece.outline) sew.push_back(piece.vertices2d[v]);
    polygon(piece, sew);
  }
  svg << "</g>\n<g id=\"labels\" font-family=\"sans-serif\" text-anchor=\"middle\" fill=\"black\">\n";
  for (const auto& piece : pattern.pieces) {
    // The piece's area centroid (of its outline polygon).
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double area = 0;
    for (std::size_t k = 0; k < piece.outline.size(); ++k) {
      const Eigen::Vector2d a = placed(piece, piece.outline[k]);
      const Eigen::Vector2d b = placed(piece, piece.outline[(k + 1) % piece.outline.size()]);
      const double cross = a.x() * b.y() - a.y() * b.x();
      area += cross;
      centre += cross * (a + b);
    }
    if (std::abs(area) > 0) centre /= 3.0 * area;
    svg << "<text class=\"piece\" x=\"" << x(centre) << "\" y=\"" << y(centre) << "\" font-size=\"6\">" << piece.id
        << "</text>\n";
  }
  for (const auto& seam : pattern.seams)
    for (const auto& side : seam.sides) {
      const PatternPiece& piece = pattern.pieces[side.piece];
      const int n = static_cast<int>(piece.outline.size());
      const int count = (side.outlineTo - side.outlineFrom + n) % n;
      const Eigen::Vector2d p = placed(piece, piece.outline[(side.outlineFrom + count / 2) % n]);
      svg << "<text class=\"seam\" x=\"" << x(p) << "\" y=\"" << y(p) << "\" font-size=\"3\">" << seam.id
          << "</text>\n";
    }
  svg << "</g>\n</svg>\n";
  return svg.str();
}

}  // namespace plush
