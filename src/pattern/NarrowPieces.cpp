#include "pattern/NarrowPieces.h"

#include "pattern/PieceShape.h"
#include "pattern/SeamAllowance.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace plush {
namespace {

// Diameter of the largest circle inside `outline`, below `limit`: bisection
// on the inward offset, which is empty once it is deeper than the circle's
// radius.
double widestBelow(const std::vector<Eigen::Vector2d>& outline, double limit) {
  constexpr double kPrecisionMm = 0.01;
  double inside = 0.0, outside = 0.5 * limit;  // radii: an offset exists / does not
  while (outside - inside > 0.5 * kPrecisionMm) {
    const double r = 0.5 * (inside + outside);
    (offsetOutline(outline, -r).empty() ? outside : inside) = r;
  }
  return 2.0 * inside;
}

}  // namespace

double narrowestSewableMm(const Pattern& pattern) {
  return std::max(2.0 * pattern.layout.allowanceMm, kNarrowestSewnMm);
}

std::vector<NarrowPiece> piecesTooNarrowToSew(const Pattern& pattern) {
  const double least = narrowestSewableMm(pattern);
  std::vector<NarrowPiece> out;
  for (const PatternPiece& piece : pattern.pieces) {
    const std::vector<Eigen::Vector2d> outline = outlinePoints(piece);
    if (!offsetOutline(outline, -0.5 * least).empty()) continue;
    out.push_back({piece.id, widestBelow(outline, least), piece.areaMm2});
  }
  std::stable_sort(out.begin(), out.end(), [](const NarrowPiece& a, const NarrowPiece& b) { return a.widestMm < b.widestMm; });
  return out;
}

const NarrowPiece* findNarrowPiece(const std::vector<NarrowPiece>& narrow, const std::string& id) {
  const auto at = std::find_if(narrow.begin(), narrow.end(), [&](const NarrowPiece& n) { return n.id == id; });
  return at == narrow.end() ? nullptr : &*at;
}

std::string describeNarrowPieces(const Pattern& pattern, const std::vector<NarrowPiece>& narrow, std::size_t named) {
  if (narrow.empty()) return "";
  const double least = narrowestSewableMm(pattern);
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << narrow.size() << (narrow.size() == 1 ? " piece is" : " pieces are")
       << " too narrow to sew at this size (nowhere " << least << " mm across"
       << (least > kNarrowestSewnMm ? ", twice the seam allowance" : "") << "): ";
  for (std::size_t k = 0; k < narrow.size() && k < named; ++k)
    line << (k ? ", " : "") << narrow[k].id << " (" << std::setprecision(1) << narrow[k].widestMm
         << " mm at its widest, " << std::setprecision(0) << narrow[k].areaMm2 << " mm^2)";
  if (narrow.size() > named) line << ", and " << narrow.size() - named << " more";
  return line.str();
}

}  // namespace plush
