// Seams (outline coverage, end points, 2D lengths) and placement (no overlap).
#include "PatternCheckDetail.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace plush::check::detail {
namespace {

using nlohmann::json;

struct Side {
  bool ok = false;
  int piece = -1;
  double length2d = 0, length3d = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
};

/// One seam side: outline edges from..to-1 (mod n), i.e. vertices outline[from]
/// to outline[to] inclusive; from == to is the whole outline (a closed seam).
Side readSide(const json& side, const std::string& where,
              const std::map<std::string, int>& byId, std::vector<Piece>& pieces, Context& ctx) {
  Side s;
  const json* name = member(side, "piece");
  if (!name || !name->is_string()) {
    ctx.fail(where + ": \"piece\" is missing or not a string");
    return s;
  }
  const auto it = byId.find(name->get<std::string>());
  if (it == byId.end()) {
    ctx.fail(where + ": no piece has id \"" + name->get<std::string>() + "\"");
    return s;
  }
  Piece& piece = pieces[it->second];
  const int n = static_cast<int>(piece.outline.size());
  if (n == 0) return s;  // the piece's outline is unusable; reported with the piece
  const json* fromJson = member(side, "outline_from");
  const json* toJson = member(side, "outline_to");
  int64_t from = -1, to = -1;
  if (!fromJson || !toJson || !asInt(*fromJson, from) || !asInt(*toJson, to) || from < 0 ||
      from >= n || to < 0 || to >= n) {
    ctx.fail(where + ": outline_from / outline_to missing or not integers in 0.." +
             std::to_string(n - 1) + " (outline of " + piece.label + ")");
    return s;
  }
  const int edges = to == from ? n : static_cast<int>((to - from + n) % n);
  for (int e = 0; e < edges; ++e) {
    const int k = static_cast<int>((from + e) % n);
    const int a = piece.outline[k], b = piece.outline[(k + 1) % n];
    ++piece.sideCover[k];
    s.length2d += std::hypot(piece.v2[b][0] - piece.v2[a][0], piece.v2[b][1] - piece.v2[a][1]);
    s.length3d += (piece.v3[b] - piece.v3[a]).norm();
  }
  s.start = piece.v3[piece.outline[from]];
  s.end = piece.v3[piece.outline[to]];
  s.piece = it->second;
  s.ok = true;
  return s;
}

/// The two sides of one seam, both in their outline's (counter-clockwise)
/// order: sewn together they run in opposite directions along the 3D curve.
void checkPair(const std::string& who, const Side& s1, const Side& s2,
               const std::vector<Piece>& pieces, Context& ctx) {
  const double tolerance = 1e-6 * ctx.lengthScale;
  const double startEnd = (s1.start - s2.end).norm(), endStart = (s1.end - s2.start).norm();
  const double startStart = (s1.start - s2.start).norm(), endEnd = (s1.end - s2.end).norm();
  if (!(startEnd <= tolerance && endStart <= tolerance)) {
    if (startStart <= tolerance && endEnd <= tolerance)
      ctx.fail(who + ": sides run in the same direction (side 1 start meets side 2 start, " +
               "side 1 end side 2 end); both in counter-clockwise outline order they must " +
               "run opposite: side 1 start is " + num(startEnd) + " mm from side 2 end");
    else
      ctx.fail(who + ": sides do not meet: side 1 start is " + num(startEnd) +
               " mm from side 2 end, side 1 end " + num(endStart) + " mm from side 2 start");
  }
  const double a = s1.length2d, b = s2.length2d, longer = std::max(a, b);
  const double mismatch = longer > 0 ? std::fabs(a - b) / longer : 0;
  ctx.report.maxSeamMismatch = std::max(ctx.report.maxSeamMismatch, mismatch);
  if (mismatch > 0.005 + 1e-12)
    ctx.fail(who + ": 2D lengths differ by " + num(100 * mismatch) + " % (" + num(a) +
             " mm on " + pieces[s1.piece].label + ", " + num(b) + " mm on " +
             pieces[s2.piece].label + "), limit 0.5 %");
  // Both sides are one cut in one mesh: the same 3D polyline up to rounding.
  const double longer3d = std::max(s1.length3d, s2.length3d);
  if (longer3d > 0 && std::fabs(s1.length3d - s2.length3d) > 1e-4 * longer3d)
    ctx.fail(who + ": sides are not the same 3D curve: 3D lengths " + num(s1.length3d) +
             " mm and " + num(s2.length3d) + " mm");
}

}  // namespace

void checkSeams(const json& pattern, std::vector<Piece>& pieces, Context& ctx) {
  std::map<std::string, int> byId;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i)
    if (!byId.emplace(pieces[i].label, i).second)
      ctx.fail("pieces: id \"" + pieces[i].label + "\" is used again by pieces[" +
               std::to_string(i) + "]");
  const json* seams = member(pattern, "seams");
  if (!seams || !seams->is_array()) {
    ctx.fail("seams: missing or not an array (0 seams)");
  } else {
    ctx.report.seams = static_cast<int>(seams->size());
    std::set<std::string> seamIds;
    static const std::set<std::string> kTypes = {"structural", "segmentation", "texture", "template", "dart"};
    for (size_t i = 0; i < seams->size(); ++i) {
      const json& seam = (*seams)[i];
      const json* id = member(seam, "id");
      const bool idOk = id && id->is_string() && !id->get<std::string>().empty();
      const std::string who = idOk ? id->get<std::string>() : "seams[" + std::to_string(i) + "]";
      if (!seam.is_object()) {
        ctx.fail(who + ": not an object");
        continue;
      }
      if (!idOk) ctx.fail(who + ": \"id\" is missing or not a non-empty string");
      else if (!seamIds.insert(who).second) ctx.fail(who + ": id used again by seams[" +
                                                      std::to_string(i) + "]");
      const json* type = member(seam, "type");
      const bool typeOk = type && type->is_string() && kTypes.count(type->get<std::string>());
      if (!typeOk) ctx.fail(who + ": \"type\" is not structural, segmentation, texture or dart");
      const json* sides = member(seam, "sides");
      if (!sides || !sides->is_array() || sides->empty() || sides->size() > 2) {
        ctx.fail(who + ": \"sides\" must be an array of 1 or 2 sides (has " +
                 std::to_string(sides && sides->is_array() ? sides->size() : 0) + ")");
        continue;
      }
      std::vector<Side> read;
      for (size_t k = 0; k < sides->size(); ++k)
        read.push_back(readSide((*sides)[k], who + " side " + std::to_string(k + 1), byId,
                                pieces, ctx));
      if (read[0].ok) ctx.report.seamLengthMm += read[0].length3d;
      const bool pair = read.size() == 2 && read[0].ok && read[1].ok;
      if (typeOk && *type == "dart" && pair && read[0].piece != read[1].piece)
        ctx.fail(who + ": a dart has both sides on one piece, not on " +
                 pieces[read[0].piece].label + " and " + pieces[read[1].piece].label);
      if (pair) checkPair(who, read[0], read[1], pieces, ctx);
    }
  }
  // Every outline edge belongs to exactly one seam side.
  for (const Piece& piece : pieces) {
    int uncovered = 0, doubled = 0, exampleUncovered = -1, exampleDoubled = -1;
    for (int k = 0; k < static_cast<int>(piece.sideCover.size()); ++k) {
      if (piece.sideCover[k] == 0 && uncovered++ == 0) exampleUncovered = k;
      if (piece.sideCover[k] > 1 && doubled++ == 0) exampleDoubled = k;
    }
    if (uncovered > 0)
      ctx.fail(piece.label + ": " + std::to_string(uncovered) + " of " +
               std::to_string(piece.sideCover.size()) +
               " outline edges are in no seam side, e.g. outline edge " +
               std::to_string(exampleUncovered));
    if (doubled > 0)
      ctx.fail(piece.label + ": " + std::to_string(doubled) +
               " outline edge(s) are in more than one seam side, e.g. outline edge " +
               std::to_string(exampleDoubled) + " (in " +
               std::to_string(piece.sideCover[exampleDoubled]) + " sides)");
  }
}

void checkPlacement(const std::vector<Piece>& pieces, Context& ctx, const std::string& what) {
  struct Placed {
    int piece;
    std::vector<Point2> polygon;
    double minX, maxX, minY, maxY;
  };
  std::map<int, std::vector<Placed>> sheets;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
    const Piece& p = pieces[i];
    std::vector<Point2> local = p.cut;
    if (local.empty())
      for (int v : p.outline) local.push_back(p.v2[v]);
    if (!p.placed || local.size() < 3) continue;
    // Rotate counter-clockwise about the origin, then translate.
    const double theta = p.rotationDeg * (3.14159265358979323846 / 180.0);
    const double c = std::cos(theta), s = std::sin(theta);
    Placed placed{i, {}, INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (const Point2& q : local) {
      const Point2 r{c * q[0] - s * q[1] + p.x, s * q[0] + c * q[1] + p.y};
      placed.polygon.push_back(r);
      placed.minX = std::min(placed.minX, r[0]), placed.maxX = std::max(placed.maxX, r[0]);
      placed.minY = std::min(placed.minY, r[1]), placed.maxY = std::max(placed.maxY, r[1]);
    }
    sheets[p.sheet].push_back(std::move(placed));
  }
  for (const auto& [sheet, placed] : sheets) {
    std::vector<Segment> segments;
    for (int q = 0; q < static_cast<int>(placed.size()); ++q) {
      const auto& poly = placed[q].polygon;
      for (int k = 0; k < static_cast<int>(poly.size()); ++k)
        segments.push_back({poly[k], poly[(k + 1) % poly.size()], q, k});
    }
    std::set<std::pair<int, int>> reported;
    const auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    const auto label = [&](int q) { return pieces[placed[q].piece].label; };
    const std::string where = " on sheet " + std::to_string(sheet);
    forEachIntersectingPair(
        segments,
        [&](int i, int j) {
          return segments[i].group != segments[j].group &&
                 !reported.count(key(segments[i].group, segments[j].group));
        },
        [&](int i, int j) {
          const Segment &s = segments[i], &t = segments[j];
          reported.insert(key(s.group, t.group));
          ctx.fail(what + ": " + label(s.group) + " and " + label(t.group) + " overlap" +
                   where + ": edge " + std::to_string(s.index) + " of " + label(s.group) +
                   " meets edge " + std::to_string(t.index) + " of " + label(t.group) +
                   " near (" + num(s.a[0]) + ", " + num(s.a[1]) + ") mm");
          return true;
        });
    // No crossing: the pair is disjoint unless one lies inside the other.
    for (int a = 0; a < static_cast<int>(placed.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(placed.size()); ++b) {
        const Placed &A = placed[a], &B = placed[b];
        if (reported.count({a, b}) || A.maxX < B.minX || B.maxX < A.minX || A.maxY < B.minY ||
            B.maxY < A.minY)
          continue;
        const bool aInB = windingNumber(B.polygon, A.polygon[0]) != 0;
        if (aInB || windingNumber(A.polygon, B.polygon[0]) != 0)
          ctx.fail(what + ": " + label(aInB ? a : b) + " lies inside " + label(aInB ? b : a) +
                   where + " (its vertex 0 at (" + num((aInB ? A : B).polygon[0][0]) + ", " +
                   num((aInB ? A : B).polygon[0][1]) + ") mm)");
      }
  }
}

}  // namespace plush::check::detail
