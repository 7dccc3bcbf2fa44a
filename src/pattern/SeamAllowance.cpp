#include "pattern/SeamAllowance.h"

#include <clipper.hpp>

#include <cmath>

namespace plush {
namespace {
// Clipper works on integers: 1 unit = 1 micrometre.
constexpr double kScale = 1000.0;
}  // namespace

std::vector<Eigen::Vector2d> offsetOutline(const std::vector<Eigen::Vector2d>& outline, double allowanceMm) {
  ClipperLib::Path path;
  for (const auto& p : outline)
    path.push_back({static_cast<ClipperLib::cInt>(std::llround(p.x() * kScale)),
                    static_cast<ClipperLib::cInt>(std::llround(p.y() * kScale))});
  ClipperLib::ClipperOffset offset(2.0, 0.05 * kScale);
  offset.AddPath(path, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths result;
  offset.Execute(result, allowanceMm * kScale);
  // The outer boundary is the path of largest area (holes are negative).
  const ClipperLib::Path* outer = nullptr;
  double best = 0;
  for (const auto& p : result) {
    const double area = ClipperLib::Area(p);
    if (area > best) best = area, outer = &p;
  }
  std::vector<Eigen::Vector2d> cut;
  if (!outer) return cut;
  // The offset can step back by a few micrometres where round joins meet
  // (the dragon's P58: a 3 um edge turned back, so its neighbours crossed);
  // vertices within 10 um of another, or of their neighbours' line, go.
  ClipperLib::Path cleaned;
  ClipperLib::CleanPolygon(*outer, cleaned, 0.01 * kScale);
  if (cleaned.size() >= 3) outer = &cleaned;
  for (const auto& q : *outer) cut.emplace_back(static_cast<double>(q.X) / kScale, static_cast<double>(q.Y) / kScale);
  return cut;
}

}  // namespace plush
