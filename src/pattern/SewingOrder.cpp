#include "pattern/SewingOrder.h"

#include "mesh/UnionFind.h"
#include "pattern/NarrowPieces.h"
#include "pattern/PieceShape.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace plush {
namespace {

Eigen::Vector3d outline3d(const PatternPiece& piece, int k) {
  const int n = static_cast<int>(piece.outline.size());
  return piece.vertices3d[piece.outline[((k % n) + n) % n]];
}

// Straightness (chord / length, in 3D) and mean height of a seam's first side.
void seamShape(const Pattern& pattern, const PatternSeam& seam, const Eigen::Vector3d& up, double& straightness,
               double& height) {
  const PatternSeamSide& side = seam.sides[0];
  const PatternPiece& piece = pattern.pieces[side.piece];
  const int n = static_cast<int>(piece.outline.size());
  const int count = (side.outlineTo - side.outlineFrom + n) % n;
  double length = 0.0;
  height = 0.0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d a = outline3d(piece, side.outlineFrom + i), b = outline3d(piece, side.outlineFrom + i + 1);
    length += (b - a).norm();
    height += 0.5 * (a + b).dot(up) * (b - a).norm();
  }
  height = length > 0 ? height / length : 0.0;
  const double chord = (outline3d(piece, side.outlineTo) - outline3d(piece, side.outlineFrom)).norm();
  straightness = length > 0 ? chord / length : 0.0;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

void planSewing(Pattern& pattern, const Eigen::Vector3d& up) {
  pattern.sewingOrder.clear();
  pattern.openingSeam = -1;
  const int pieces = static_cast<int>(pattern.pieces.size());
  const int seams = static_cast<int>(pattern.seams.size());

  // The opening: among seams between two pieces, the best length (up to the
  // opening wanted) x straightness, low seams first.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& piece : pattern.pieces)
    for (const auto& p : piece.vertices3d) lo = std::min(lo, p.dot(up)), hi = std::max(hi, p.dot(up));
  const double wanted = std::max(40.0, 0.2 * (hi - lo));
  double bestScore = 0.0;
  for (int s = 0; s < seams; ++s) {
    const PatternSeam& seam = pattern.seams[s];
    if (seam.sides.size() != 2 || seam.type == "dart") continue;
    double straightness, height;
    seamShape(pattern, seam, up, straightness, height);
    const double relativeHeight = hi > lo ? (height - lo) / (hi - lo) : 0.5;
    const double score = std::min(seam.length3d, 2.0 * wanted) * straightness * straightness * (1.3 - 0.6 * relativeHeight);
    if (score > bestScore) bestScore = score, pattern.openingSeam = s;
  }
  if (pattern.openingSeam >= 0) {
    const double length = pattern.seams[pattern.openingSeam].length3d;
    const double open = std::min(wanted, 0.6 * length);
    pattern.openingFromMm = 0.5 * (length - open);
    pattern.openingToMm = 0.5 * (length + open);
  }

  // Darts close first: they shape a piece before it meets another; then the
  // seams that close a piece on itself (into a tube).
  for (int pass = 0; pass < 2; ++pass)
    for (int s = 0; s < seams; ++s) {
      const PatternSeam& seam = pattern.seams[s];
      if (seam.sides.size() != 2 || seam.sides[0].piece != seam.sides[1].piece) continue;
      const bool dart = dartSideIntoTip(seam) >= 0;
      const std::string& id = pattern.pieces[seam.sides[0].piece].id;
      if (dart == (pass == 0)) pattern.sewingOrder.push_back({s, dart ? "dart on " + id : "sews " + id + " to itself"});
    }
  // Then, repeatedly, the seam that joins the smallest assembly to another,
  // and every seam that closes within an assembly as soon as it can.
  UnionFind groups(pieces);
  std::vector<double> groupArea(pieces);
  for (int p = 0; p < pieces; ++p) groupArea[p] = pattern.pieces[p].areaMm2;
  std::vector<char> done(seams, 0);
  for (const auto& step : pattern.sewingOrder) done[step.seam] = 1;
  if (pattern.openingSeam >= 0) done[pattern.openingSeam] = 1;
  for (;;) {
    int best = -1;
    double bestKey = std::numeric_limits<double>::infinity();
    for (int s = 0; s < seams; ++s) {
      if (done[s] || pattern.seams[s].sides.size() != 2) continue;
      const int a = groups.find(pattern.seams[s].sides[0].piece), b = groups.find(pattern.seams[s].sides[1].piece);
      // Closing seams first (key below any area), then the smallest join.
      const double key = a == b ? -pattern.seams[s].length3d : std::min(groupArea[a], groupArea[b]);
      if (key < bestKey) bestKey = key, best = s;
    }
    if (best < 0) break;
    done[best] = 1;
    const PatternSeam& seam = pattern.seams[best];
    const int pa = seam.sides[0].piece, pb = seam.sides[1].piece;
    const int a = groups.find(pa), b = groups.find(pb);
    std::string note = "joins " + pattern.pieces[pa].id + " to " + pattern.pieces[pb].id;
    if (a == b) {
      note += " (closes the shape)";
    } else {
      const double area = groupArea[a] + groupArea[b];
      groups.unite(a, b);
      groupArea[groups.find(a)] = area;
    }
    pattern.sewingOrder.push_back({best, note});
  }
  if (pattern.openingSeam >= 0) {
    const PatternSeam& seam = pattern.seams[pattern.openingSeam];
    pattern.sewingOrder.push_back(
        {pattern.openingSeam, "joins " + pattern.pieces[seam.sides[0].piece].id + " to " +
                                  pattern.pieces[seam.sides[1].piece].id + "; leave " +
                                  format("%.0f", pattern.openingToMm - pattern.openingFromMm) +
                                  " mm open where both pieces are marked \"opening\"; turn, stuff, close by hand"});
  }
  // A rough estimate for a home machine: 2 minutes to pin and match the
  // notches of each seam, 1 minute per 10 cm sewn, 20 minutes to turn,
  // stuff and close the opening by hand.
  pattern.sewingMinutes = 2.0 * static_cast<double>(pattern.sewingOrder.size()) + pattern.seamLengthMm / 100.0 + 20.0;
}

std::vector<std::string> sewingSheet(const Pattern& pattern) {
  std::vector<std::string> lines;
  lines.push_back("Sewing order: " + (pattern.modelName.empty() ? pattern.meshName : pattern.modelName));
  lines.push_back("");
  lines.push_back("Cut (right sides of the fabric up, pile along the grain arrows):");
  const std::vector<NarrowPiece> narrow = piecesTooNarrowToSew(pattern);
  for (const auto& piece : pattern.pieces) {
    if (!piece.mirrorOf.empty()) continue;
    bool pair = false;
    for (const auto& other : pattern.pieces) pair = pair || other.mirrorOf == piece.id;
    std::string line = "  " + piece.id + (pair ? ": cut 2, one mirrored" : ": cut 1") + format(", %.1f cm2", piece.areaMm2 / 100.0);
    if (const NarrowPiece* n = findNarrowPiece(narrow, piece.id))
      line += format("; too narrow to sew at this size (%.1f mm at its widest)", n->widestMm);
    lines.push_back(line);
  }
  lines.push_back("Slit every dart along its centre line (grey, dashed) up to its tip.");
  lines.push_back("");
  lines.push_back("Sew right sides together, matching the notches; seam allowance " +
                  format("%.0f mm", pattern.layout.allowanceMm) + ":");
  // Steps in a row that do the same (join the same two pieces) read as one.
  int step = 1;
  for (std::size_t i = 0; i < pattern.sewingOrder.size();) {
    std::size_t j = i;
    std::string ids;
    double length = 0.0;
    for (; j < pattern.sewingOrder.size() && pattern.sewingOrder[j].note == pattern.sewingOrder[i].note; ++j) {
      ids += (ids.empty() ? "" : ", ") + pattern.seams[pattern.sewingOrder[j].seam].id;
      length += pattern.seams[pattern.sewingOrder[j].seam].length3d;
    }
    lines.push_back(format("  %2.0f. ", step++) + ids + format(" (%.0f mm", length) + ", " +
                    pattern.seams[pattern.sewingOrder[i].seam].type + "): " + pattern.sewingOrder[i].note);
    i = j;
  }
  lines.push_back("");
  lines.push_back(format("Total seam length %.2f m, ", pattern.seamLengthMm / 1000.0) +
                  std::to_string(pattern.sewingOrder.size()) + " seams.");
  lines.push_back(format("Estimated sewing time: %.0f minutes", pattern.sewingMinutes) +
                  " (2 min per seam to pin, 1 min per 10 cm sewn, 20 min to stuff and close).");
  return lines;
}

}  // namespace plush
