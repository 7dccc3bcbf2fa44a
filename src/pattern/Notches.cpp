#include "pattern/Notches.h"

#include <algorithm>
#include <cmath>

namespace plush {
namespace {

Eigen::Vector2d outwardOfEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  return {d.y(), -d.x()};  // right of the direction: outside a counter-clockwise outline
}

Eigen::Vector2d outlineVertex(const PatternPiece& piece, int k) {
  const int n = static_cast<int>(piece.outline.size());
  return piece.vertices2d[piece.outline[((k % n) + n) % n]];
}

Eigen::Vector3d outlineVertex3d(const PatternPiece& piece, int k) {
  const int n = static_cast<int>(piece.outline.size());
  return piece.vertices3d[piece.outline[((k % n) + n) % n]];
}

}  // namespace

OutlinePoint pointOnOutline(const PatternPiece& piece, int from, double arc) {
  const int n = static_cast<int>(piece.outline.size());
  double walked = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = outlineVertex(piece, from + i), b = outlineVertex(piece, from + i + 1);
    const double len = (b - a).norm();
    if (walked + len < arc - 1e-9 && i + 1 < n) {
      walked += len;
      continue;
    }
    const double t = len > 0 ? std::clamp((arc - walked) / len, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d normal = outwardOfEdge(a, b);
    // At a vertex the notch points along the mean of the two edges' normals,
    // so the notches of two sides meeting at a corner coincide.
    if (t < 1e-9) {
      const Eigen::Vector2d before = outwardOfEdge(outlineVertex(piece, from + i - 1), a);
      return {a, (before + normal).normalized()};
    }
    if (t > 1.0 - 1e-9) {
      const Eigen::Vector2d after = outwardOfEdge(b, outlineVertex(piece, from + i + 2));
      return {b, (normal + after).normalized()};
    }
    return {a + t * (b - a), normal};
  }
  return {outlineVertex(piece, from), Eigen::Vector2d::UnitX()};
}

void placeNotches(Pattern& pattern, double spacingMm) {
  for (auto& seam : pattern.seams) {
    if (seam.sides.empty()) continue;
    const PatternSeamSide& first = seam.sides[0];
    const PatternPiece& firstPiece = pattern.pieces[first.piece];
    const Eigen::Vector3d start = outlineVertex3d(firstPiece, first.outlineFrom);
    const Eigen::Vector3d end = outlineVertex3d(firstPiece, first.outlineTo);
    const double length = first.length2d;
    // Evenly spaced, no gap wider than the spacing: ceil(length / spacing) gaps.
    const int gaps = spacingMm > 0 ? std::max(1, static_cast<int>(std::ceil(length / spacingMm - 1e-9))) : 1;
    std::vector<double> arcs;
    for (int k = 0; k <= gaps; ++k) arcs.push_back(length * k / gaps);
    for (auto& side : seam.sides) {
      const PatternPiece& piece = pattern.pieces[side.piece];
      const Eigen::Vector3d sideStart = outlineVertex3d(piece, side.outlineFrom);
      side.reversed = (&side != &seam.sides[0]) && (sideStart - end).norm() < (sideStart - start).norm();
      // The side's own length differs from the first side's by the seam
      // mismatch (about 1e-6): scale, so both ends land on the side's ends.
      const double scale = length > 0 ? side.length2d / length : 1.0;
      side.notches.clear();
      for (double s : arcs) {
        PatternNotch notch;
        notch.seamArc = s;
        notch.sideArc = side.reversed ? side.length2d - s * scale : s * scale;
        const OutlinePoint p = pointOnOutline(piece, side.outlineFrom, notch.sideArc);
        notch.at = p.at;
        notch.outward = p.outward;
        side.notches.push_back(notch);
      }
      std::sort(side.notches.begin(), side.notches.end(),
                [](const PatternNotch& a, const PatternNotch& b) { return a.sideArc < b.sideArc; });
      const OutlinePoint middle = pointOnOutline(piece, side.outlineFrom, 0.5 * side.length2d);
      side.labelAt = middle.at - 4.0 * middle.outward;
    }
  }
}

}  // namespace plush
