// The sheets (issue "Pattern sheets"): seam allowance, notches, nesting on
// the fabric and on the paper canvas, mirror pairs. Recomputed from the
// outlines; the JSON's notch arc lengths are compared, never trusted.
#include "PatternCheckDetail.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace plush::check::detail {
namespace {

using nlohmann::json;

double number(const json& object, const char* key, double fallback) {
  const json* j = member(object, key);
  double v = fallback;
  return j && asFinite(*j, v) ? v : fallback;
}

double distanceToPolygon(const std::vector<Point2>& polygon, const Point2& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point2& a = polygon[k];
    const Point2& b = polygon[(k + 1) % polygon.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]));
  }
  return best;
}

// Where a point of the side lies: arc length from the side's start, its 3D
// position (interpolated on the outline edge it projects to), and its distance.
struct OnSide {
  double arc = 0, distance = INFINITY;
  Eigen::Vector3d at3d = Eigen::Vector3d::Zero();
};

OnSide locate(const Piece& piece, int from, int to, const Point2& p) {
  const int n = static_cast<int>(piece.outline.size());
  const int edges = to == from ? n : (to - from + n) % n;
  OnSide best;
  double walked = 0;
  for (int e = 0; e < edges; ++e) {
    const int a = piece.outline[(from + e) % n], b = piece.outline[(from + e + 1) % n];
    const double dx = piece.v2[b][0] - piece.v2[a][0], dy = piece.v2[b][1] - piece.v2[a][1];
    const double len = std::hypot(dx, dy);
    const double t = len > 0 ? std::clamp(((p[0] - piece.v2[a][0]) * dx + (p[1] - piece.v2[a][1]) * dy) / (len * len), 0.0, 1.0) : 0.0;
    const double d = std::hypot(piece.v2[a][0] + t * dx - p[0], piece.v2[a][1] + t * dy - p[1]);
    if (d < best.distance) best = {walked + t * len, d, piece.v3[a] + t * (piece.v3[b] - piece.v3[a])};
    walked += len;
  }
  return best;
}

void checkAllowance(const Piece& piece, double allowance, Context& ctx) {
  if (allowance <= 0) return;
  std::vector<Point2> sew;
  for (int v : piece.outline) sew.push_back(piece.v2[v]);
  if (piece.cut.size() < 3) {
    ctx.fail(piece.label + ": no cut_outline although the seam allowance is " + num(allowance) + " mm");
    return;
  }
  // A cut line that crosses itself cannot be cut out; one that is simple and
  // holds every sew vertex at the allowance's distance holds the sew line.
  const SelfIntersection self = findSelfIntersection(piece.cut);
  if (self.found)
    ctx.fail(piece.label + ": the cut line is not a simple polygon: " +
             (self.edgeA == self.edgeB ? "edge " + std::to_string(self.edgeA) + " has zero length"
                                       : "edges " + std::to_string(self.edgeA) + " and " + std::to_string(self.edgeB) +
                                             " meet near (" + num(self.near[0]) + ", " + num(self.near[1]) + ")"));
  int outside = 0;
  for (const Point2& p : sew) outside += windingNumber(piece.cut, p) == 0 ? 1 : 0;
  if (outside > 0) ctx.fail(piece.label + ": " + std::to_string(outside) + " sew-line vertices lie outside the cut line");
  // Cut vertices lie on the offset; between them, chords of its arcs cut
  // inside by a little (about 0.1 mm measured at a 6 mm allowance).
  double nearest = INFINITY, farthest = 0;
  for (std::size_t k = 0; k < piece.cut.size(); ++k) {
    const Point2& a = piece.cut[k];
    const Point2& b = piece.cut[(k + 1) % piece.cut.size()];
    const double d = distanceToPolygon(sew, a), mid = distanceToPolygon(sew, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])});
    nearest = std::min({nearest, d, mid}), farthest = std::max(farthest, d);
  }
  for (const Point2& p : sew) nearest = std::min(nearest, distanceToPolygon(piece.cut, p));
  if (nearest < allowance - 0.15 || farthest > allowance + 0.01)
    ctx.fail(piece.label + ": the cut line is " + num(nearest) + " to " + num(farthest) +
             " mm from the sew line, not the allowance of " + num(allowance) + " mm");
}

void checkNotches(const json& seam, const std::string& who, const std::map<std::string, int>& byId,
                  const std::vector<Piece>& pieces, double spacing, Context& ctx) {
  const json* sides = member(seam, "sides");
  if (!sides || !sides->is_array()) return;
  struct Read {
    const Piece* piece = nullptr;
    int from = 0, to = 0;
    double length = 0;
    std::vector<OnSide> notches;  // ordered by the seam's direction
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
  };
  std::vector<Read> read;
  for (const json& side : *sides) {
    const json* piece = member(side, "piece");
    const json* notches = member(side, "notches");
    int64_t from = 0, to = 0;
    if (!piece || !piece->is_string() || !byId.count(piece->get<std::string>())) return;  // reported by checkSeams
    Read r;
    r.piece = &pieces[byId.at(piece->get<std::string>())];
    const int n = static_cast<int>(r.piece->outline.size());
    const json* f = member(side, "outline_from");
    const json* t = member(side, "outline_to");
    if (n == 0 || !f || !t || !asInt(*f, from) || !asInt(*t, to) || from < 0 || to < 0 || from >= n || to >= n) return;
    r.from = static_cast<int>(from), r.to = static_cast<int>(to);
    r.length = locate(*r.piece, r.from, r.to, r.piece->v2[r.piece->outline[r.to]]).arc;
    r.start = r.piece->v3[r.piece->outline[r.from]];
    if (!notches || !notches->is_array() || notches->size() < 2) {
      ctx.fail(who + ": a side on " + r.piece->label + " has " +
               std::to_string(notches && notches->is_array() ? notches->size() : 0) + " notches; both ends need one");
      return;
    }
    for (const json& notch : *notches) {
      const json* at = member(notch, "at");
      double x = 0, y = 0;
      if (!at || !at->is_array() || at->size() != 2 || !asFinite((*at)[0], x) || !asFinite((*at)[1], y)) {
        ctx.fail(who + ": a notch on " + r.piece->label + " has no \"at\" [x, y]");
        return;
      }
      const OnSide on = locate(*r.piece, r.from, r.to, {x, y});
      if (on.distance > 0.01) {
        ctx.fail(who + ": a notch on " + r.piece->label + " is " + num(on.distance) + " mm off its seam side");
        return;
      }
      r.notches.push_back(on);
    }
    std::sort(r.notches.begin(), r.notches.end(), [](const OnSide& a, const OnSide& b) { return a.arc < b.arc; });
    read.push_back(std::move(r));
  }
  if (read.size() != 2) return;
  // The second side runs the other way along the seam: its arcs count from its end.
  std::reverse(read[1].notches.begin(), read[1].notches.end());
  for (auto& on : read[1].notches) on.arc = read[1].length - on.arc;
  const std::vector<OnSide>& a = read[0].notches;
  const std::vector<OnSide>& b = read[1].notches;
  if (a.size() != b.size()) {
    ctx.fail(who + ": " + std::to_string(a.size()) + " notches on " + read[0].piece->label + " but " +
             std::to_string(b.size()) + " on " + read[1].piece->label);
    return;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::fabs(a[k].arc - b[k].arc) > 0.1)
      return ctx.fail(who + ": notch " + std::to_string(k + 1) + " is at " + num(a[k].arc) + " mm on one side and " +
                      num(b[k].arc) + " mm on the other");
    if ((a[k].at3d - b[k].at3d).norm() > 0.5)
      return ctx.fail(who + ": notch " + std::to_string(k + 1) + "'s two halves are " +
                      num((a[k].at3d - b[k].at3d).norm()) + " mm apart on the toy");
    if (k > 0 && spacing > 0 && a[k].arc - a[k - 1].arc > spacing + 0.1)
      return ctx.fail(who + ": notches " + std::to_string(k) + " and " + std::to_string(k + 1) + " are " +
                      num(a[k].arc - a[k - 1].arc) + " mm apart, more than the spacing of " + num(spacing) + " mm");
  }
  if (a.front().arc > 0.01 || std::fabs(a.back().arc - read[0].length) > 0.01)
    ctx.fail(who + ": the end notches are not at the ends of the seam (" + num(a.front().arc) + " and " +
             num(a.back().arc) + " of " + num(read[0].length) + " mm)");
}

}  // namespace

void checkSheets(const json& pattern, const std::vector<Piece>& pieces, Context& ctx) {
  const json* layout = member(pattern, "layout");
  if (!layout || !layout->is_object()) return ctx.fail("layout: missing or not an object");
  const double allowance = number(*layout, "allowance_mm", -1), spacing = number(*layout, "notch_spacing_mm", -1);
  const double width = number(*layout, "fabric_width_mm", -1), length = number(*layout, "fabric_length_mm", -1);
  if (allowance < 0 || spacing < 0 || !(width > 0) || !(length > 0))
    return ctx.fail("layout: allowance_mm, notch_spacing_mm, fabric_width_mm or fabric_length_mm missing");
  std::map<std::string, int> byId;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) byId.emplace(pieces[i].label, i);
  // With a pile, every grain arrow points down the fabric (-y) as placed.
  const json* rotations = member(*layout, "rotations");
  const json* piecesList = member(pattern, "pieces");
  if (rotations && *rotations == "grain" && piecesList && piecesList->is_array() && piecesList->size() == pieces.size())
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const json* grain = member((*piecesList)[i], "grain");
      double gx = 0, gy = 0;
      if (!grain || !grain->is_array() || grain->size() != 2 || !asFinite((*grain)[0], gx) || !asFinite((*grain)[1], gy)) {
        ctx.fail(pieces[i].label + ": no grain [x, y]");
        continue;
      }
      const double theta = pieces[i].rotationDeg * (3.14159265358979323846 / 180.0);
      const double px = std::cos(theta) * gx - std::sin(theta) * gy, py = std::sin(theta) * gx + std::cos(theta) * gy;
      if (std::hypot(px, py + 1.0) > 1e-3)
        ctx.fail(pieces[i].label + ": its grain arrow points (" + num(px) + ", " + num(py) +
                 ") on the fabric, not down it (0, -1)");
    }
  for (const Piece& piece : pieces) {
    if (piece.outline.empty()) continue;
    checkAllowance(piece, allowance, ctx);
    // On the fabric: inside its width and the length reported.
    std::vector<Point2> local = piece.cut;
    if (local.empty())
      for (int v : piece.outline) local.push_back(piece.v2[v]);
    const double theta = piece.rotationDeg * (3.14159265358979323846 / 180.0);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const Point2& q : local) {
      const double x = std::cos(theta) * q[0] - std::sin(theta) * q[1] + piece.x;
      const double y = std::sin(theta) * q[0] + std::cos(theta) * q[1] + piece.y;
      lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x), lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
    }
    if (piece.placed && (lo[0] < -0.01 || hi[0] > width + 0.01 || lo[1] < -0.01 || hi[1] > length + 0.01))
      ctx.fail(piece.label + ": placed at x " + num(lo[0]) + ".." + num(hi[0]) + ", y " + num(lo[1]) + ".." + num(hi[1]) +
               " mm, outside the fabric " + num(width) + " x " + num(length) + " mm");
  }
  if (const json* seams = member(pattern, "seams"); seams && seams->is_array())
    for (std::size_t i = 0; i < seams->size(); ++i) {
      const json* id = member((*seams)[i], "id");
      checkNotches((*seams)[i], id && id->is_string() ? id->get<std::string>() : "seams[" + std::to_string(i) + "]",
                   byId, pieces, spacing, ctx);
    }
  // The paper: every piece but a mirror image, without overlap.
  const json* piecesJson = member(pattern, "pieces");
  if (!piecesJson || !piecesJson->is_array() || piecesJson->size() != pieces.size()) return;
  std::vector<Piece> printed;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const json& p = (*piecesJson)[i];
    const json* mirror = member(p, "mirror_of");
    if (mirror && mirror->is_string()) {
      const std::string of = mirror->get<std::string>();
      const json* partner = byId.count(of) ? member((*piecesJson)[byId[of]], "mirror_of") : nullptr;
      if (!byId.count(of) || (partner && !partner->is_null()))
        ctx.fail(pieces[i].label + ": mirror_of \"" + of + "\" is not a printed piece");
      continue;
    }
    const json* place = member(p, "print_placement");
    Piece copy = pieces[i];
    if (!place || !place->is_object()) {
      ctx.fail(pieces[i].label + ": no print_placement although it is printed");
      continue;
    }
    copy.x = number(*place, "x", 0), copy.y = number(*place, "y", 0);
    copy.rotationDeg = number(*place, "rotation_deg", 0);
    copy.sheet = 0;
    printed.push_back(std::move(copy));
  }
  checkPlacement(printed, ctx, "print_placement");
}

}  // namespace plush::check::detail
