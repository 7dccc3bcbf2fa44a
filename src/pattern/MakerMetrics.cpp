#include "pattern/MakerMetrics.h"

#include "pattern/MirrorPairs.h"
#include "pattern/NarrowPieces.h"
#include "pattern/PieceShape.h"
#include "util/WeightedPercentile.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace plush {

PieceMakerFigures pieceMakerFigures(const PatternPiece& piece, double mirrorToleranceMm) {
  PieceMakerFigures f;
  const std::vector<Eigen::Vector2d> outline = outlinePoints(piece);
  if (outline.size() < 3) return f;
  double perimeter = 0.0;
  resampledByArcLength(outline, 1, &perimeter);
  const int count = std::max(8, static_cast<int>(std::lround(perimeter / kMakerResampleMm)));
  const std::vector<Eigen::Vector2d> ring = resampledByArcLength(outline, count);
  double length = 0.0, turning = 0.0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d in = ring[i] - ring[(i + count - 1) % count], out = ring[(i + 1) % count] - ring[i];
    length += out.norm();
    if (in.squaredNorm() > 0 && out.squaredNorm() > 0)
      turning += std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
  }
  const double area = std::abs(polygonArea(ring));
  f.q = length > 0 ? 4.0 * M_PI * area / (length * length) : 0.0;
  f.turning = turning / (2.0 * M_PI);
  f.selfSymmetric = isSelfSymmetric(piece, mirrorToleranceMm);
  return f;
}

void measureForMaker(Pattern& pattern, double mirrorToleranceMm) {
  MakerFigures m;
  std::set<std::string> twins;
  for (const PatternPiece& piece : pattern.pieces)
    if (!piece.mirrorOf.empty()) twins.insert(piece.id), twins.insert(piece.mirrorOf);
  double total = 0.0, mirrored = 0.0, symmetric = 0.0, q = 0.0, turning = 0.0;
  m.minQ = pattern.pieces.empty() ? 0.0 : 1.0;
  std::vector<std::pair<double, double>> along, across;  // |strain|, 3D area
  for (const PatternPiece& piece : pattern.pieces) {
    const double area = piece.areaMm2;
    const bool twin = twins.count(piece.id) > 0;
    const PieceMakerFigures f = pieceMakerFigures(piece, mirrorToleranceMm);
    total += area;
    q += area * f.q;
    turning += area * f.turning;
    m.minQ = std::min(m.minQ, f.q);
    m.maxTurning = std::max(m.maxTurning, f.turning);
    if (twin) mirrored += area;
    else if (f.selfSymmetric) symmetric += area;
    if (piece.mirrorOf.empty()) ++m.drawings;
    const Eigen::Vector2d grain = piece.grain.normalized(), crossGrain(-grain.y(), grain.x());
    for (const auto& t : piece.triangles) {
      Eigen::Matrix2d flat;
      Eigen::Matrix<double, 3, 2> model;
      flat << piece.vertices2d[t[1]] - piece.vertices2d[t[0]], piece.vertices2d[t[2]] - piece.vertices2d[t[0]];
      model << piece.vertices3d[t[1]] - piece.vertices3d[t[0]], piece.vertices3d[t[2]] - piece.vertices3d[t[0]];
      const double a3 = 0.5 * model.col(0).cross(model.col(1)).norm();
      if (!(std::abs(flat.determinant()) > 0) || !(a3 > 0)) continue;
      const Eigen::Matrix<double, 3, 2> toModel = model * flat.inverse();
      along.push_back({std::abs((toModel * grain).norm() - 1.0), a3});
      across.push_back({std::abs((toModel * crossGrain).norm() - 1.0), a3});
    }
  }
  if (total > 0) {
    m.meanQ = q / total;
    m.meanTurning = turning / total;
    m.mirroredShare = mirrored / total;
    m.selfSymmetricShare = symmetric / total;
  }
  m.narrowPieces = static_cast<int>(piecesTooNarrowToSew(pattern).size());
  m.stretchAlong = weightedPercentile(std::move(along), 0.99);
  m.stretchAcross = weightedPercentile(std::move(across), 0.99);
  pattern.maker = m;
}

std::string makerSummary(const Pattern& pattern) {
  const MakerFigures& m = pattern.maker;
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "maker: " << pattern.pieces.size() << " pieces in " << m.drawings
       << " drawings, Q " << m.meanQ << " mean (" << m.minQ << " least), turning " << std::setprecision(1)
       << m.meanTurning << " mean (" << m.maxTurning << " most), mirror pairs " << std::setprecision(0)
       << 100.0 * m.mirroredShare << " % and symmetric pieces " << 100.0 * m.selfSymmetricShare
       << " % of the area, " << m.narrowPieces << " too narrow, fabric stretch " << std::setprecision(1)
       << 100.0 * m.stretchAlong << " % along the grain and " << 100.0 * m.stretchAcross << " % across";
  return line.str();
}

}  // namespace plush
