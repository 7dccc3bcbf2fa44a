#include "pattern/Nesting.h"

#include "mesh/Errors.h"
#include "pattern/PieceShape.h"

// libnest2d is header-only and configured by macros; without a threading
// macro its parallel loop runs nothing and every no-fit polygon is empty
// ("Error while merging geometries"). The OpenMP one, in a file compiled
// without -fopenmp, runs its loops in order on this thread. The std one
// starts a thread per piece for every no-fit polygon, whatever the config
// says, and starting threads took longer than the nesting's own work.
#define LIBNEST2D_GEOMETRIES_clipper
#define LIBNEST2D_OPTIMIZER_nlopt
#define LIBNEST2D_THREADING_omp
#include <libnest2d/libnest2d.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace plush {
namespace {

// Clipper works on integers: 1 unit = 1 micrometre.
constexpr double kScale = 1000.0;

ClipperLib::IntPoint toInt(const Eigen::Vector2d& p) {
  return {static_cast<ClipperLib::cInt>(std::llround(p.x() * kScale)),
          static_cast<ClipperLib::cInt>(std::llround(p.y() * kScale))};
}

Eigen::Vector2d rotated(const Eigen::Vector2d& p, double radians) {
  return {std::cos(radians) * p.x() - std::sin(radians) * p.y(), std::sin(radians) * p.x() + std::cos(radians) * p.y()};
}

}  // namespace

int nestRotationSteps(NestRotations rotations) {
  return rotations == NestRotations::Fixed ? 1 : rotations == NestRotations::Free ? 24 : 4;
}

NestResult nestShapes(const std::vector<std::vector<Eigen::Vector2d>>& shapes, const NestOptions& options) {
  using namespace libnest2d;
  const bool fixed = options.rotations == NestRotations::Fixed;
  if (fixed && options.fixedRotationDeg.size() != shapes.size())
    throw std::invalid_argument("nestShapes: Fixed rotations need one rotation per shape");
  // Rotations the placer tries, added to each item's start rotation.
  std::vector<double> rotations;
  const int steps = nestRotationSteps(options.rotations);
  for (int k = 0; k < steps; ++k) rotations.push_back(2.0 * M_PI * k / steps);

  NestResult result;
  result.placements.resize(shapes.size());
  if (shapes.empty()) return result;
  std::vector<Item> items;
  std::vector<double> startRotation;  // per shape: the one that fits across (radians)
  double totalArea = 0.0, stripLength = 0.0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    // libnest2d wants clockwise, closed contours.
    ClipperLib::Path path;
    for (auto it = shapes[i].rbegin(); it != shapes[i].rend(); ++it) path.push_back(toInt(*it));
    path.push_back(path.front());
    PolygonImpl polygon(path);
    Item item(shapelike::convexHull(polygon));
    // The narrowest allowed rotation must fit across the fabric.
    double narrowest = std::numeric_limits<double>::infinity(), tallest = 0.0;
    double start = fixed ? options.fixedRotationDeg[i] * M_PI / 180.0 : 0.0;
    double startHeight = std::numeric_limits<double>::infinity();
    for (double step : rotations) {
      const double r = (fixed ? start : 0.0) + step;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, ylo = lo, yhi = -lo;
      for (const auto& p : shapes[i]) {
        const Eigen::Vector2d q = rotated(p, r);
        lo = std::min(lo, q.x()), hi = std::max(hi, q.x()), ylo = std::min(ylo, q.y()), yhi = std::max(yhi, q.y());
      }
      narrowest = std::min(narrowest, hi - lo);
      if (!fixed && hi - lo + options.gapMm <= options.widthMm && yhi - ylo < startHeight) startHeight = yhi - ylo, start = r;
      tallest = std::max(tallest, yhi - ylo);
    }
    if (narrowest + options.gapMm > options.widthMm)
      throw InvalidInput("piece " + std::to_string(i + 1) + " is " + std::to_string(static_cast<int>(std::ceil(narrowest - 1e-6))) +
                         (fixed ? " mm wide along its grain" : " mm wide at its narrowest") + ", more than the fabric width of " +
                         std::to_string(static_cast<int>(options.widthMm)) + " mm");
    stripLength += tallest + options.gapMm;
    totalArea += polygonArea(shapes[i]);
    // The placer tries the rotations only from the second piece on: the
    // first (largest) one keeps its start, the shortest that fits.
    item.rotation(start);
    startRotation.push_back(start);
    items.push_back(std::move(item));
  }

  // The bin: the fabric's width, and a length every piece fits into one
  // after another on either side of the first, which starts in the bin's
  // middle (a long first piece left too little room for the next one
  // otherwise). Nesting keeps the used length short; the layout is moved to
  // y = 0 afterwards.
  const auto width = static_cast<ClipperLib::cInt>(options.widthMm * kScale);
  const auto length = static_cast<ClipperLib::cInt>((stripLength + options.gapMm) * kScale);  // scales the score
  const auto binLength = static_cast<ClipperLib::cInt>((2.0 * stripLength + options.gapMm) * kScale);
  // Items are inflated by half the gap while nesting: the bin is too, so a
  // piece may touch the fabric's edge.
  const auto half = static_cast<ClipperLib::cInt>(0.5 * options.gapMm * kScale) + 1;
  const Box bin(Point(-half, -half), Point(width + half, binLength));
  NestConfig<NfpPlacer, FirstFitSelection> config;
  config.placer_config.rotations.assign(rotations.begin(), rotations.end());
  config.placer_config.alignment = NfpPlacer::Config::Alignment::DONT_ALIGN;
  config.placer_config.starting_point = NfpPlacer::Config::Alignment::CENTER;
  config.placer_config.parallel = false;  // the same layout on every run
  Box pile;
  bool havePile = false;
  config.placer_config.before_packing = [&](const nfp::Shapes<PolygonImpl>& merged, const auto&, const auto&) {
    havePile = !merged.empty();
    if (havePile) pile = shapelike::boundingBox(merged);
  };
  // Score: the fabric length the pile would use, then a pull to the left;
  // leaving the fabric costs more than any length. (The first piece starts
  // in the bin's middle; the layout is moved to y = 0 afterwards.)
  config.placer_config.object_function = [&](const Item& item) {
    const Box box = item.boundingBox();
    double top = static_cast<double>(getY(box.maxCorner())), bottom = static_cast<double>(getY(box.minCorner()));
    if (havePile) {
      top = std::max(top, static_cast<double>(getY(pile.maxCorner())));
      bottom = std::min(bottom, static_cast<double>(getY(pile.minCorner())));
    }
    double score = (top - bottom) / length + 0.02 * static_cast<double>(getX(box.center())) / width;
    if (getX(box.minCorner()) < -half || getX(box.maxCorner()) > width + half) score += 10.0;
    return score;
  };
  nest(items, bin, static_cast<ClipperLib::cInt>(options.gapMm * kScale), config, NestControl{});

  // A piece the placer found no room for (on fabric not much wider than the
  // pieces it can miss the narrow band beside the pile) goes to a row of its
  // own past the others, turned as it fits.
  std::vector<char> unplaced(items.size(), 0);
  for (std::size_t i = 0; i < items.size(); ++i) {
    unplaced[i] = items[i].binId() != 0;
    result.unplaced += unplaced[i];
    const auto t = items[i].translation();
    NestPlacement& placement = result.placements[i];
    const double radians = unplaced[i] ? startRotation[i] : static_cast<double>(items[i].rotation());
    placement.rotationDeg = std::fmod(radians * 180.0 / M_PI + 360.0, 360.0);
    placement.x = unplaced[i] ? 0.0 : static_cast<double>(getX(t)) / kScale;
    placement.y = unplaced[i] ? 0.0 : static_cast<double>(getY(t)) / kScale;
  }
  moveOverlapsApart(shapes, result.placements, options.widthMm, options.gapMm, &unplaced);
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, left = lowest;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double radians = unplaced[i] ? startRotation[i] : static_cast<double>(items[i].rotation());
    const NestPlacement& placement = result.placements[i];
    for (const auto& p : shapes[i]) {
      const Eigen::Vector2d q = rotated(p, radians) + Eigen::Vector2d(placement.x, placement.y);
      lowest = std::min(lowest, q.y()), highest = std::max(highest, q.y()), left = std::min(left, q.x());
    }
  }
  // Rounding may put a piece a micrometre left of the fabric's edge.
  for (auto& placement : result.placements) placement.y -= lowest, placement.x -= std::min(left, 0.0);
  result.lengthMm = highest - lowest;
  result.use = totalArea / (options.widthMm * result.lengthMm);
  return result;
}

int moveOverlapsApart(const std::vector<std::vector<Eigen::Vector2d>>& shapes, std::vector<NestPlacement>& placements,
                      double widthMm, double gapMm, const std::vector<char>* unplaced) {
  const std::size_t n = shapes.size();
  std::vector<Eigen::AlignedBox2d> box(n);
  std::vector<ClipperLib::Path> path(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& p : shapes[i]) {
      const Eigen::Vector2d q =
          rotated(p, placements[i].rotationDeg * M_PI / 180.0) + Eigen::Vector2d(placements[i].x, placements[i].y);
      box[i].extend(q);
      path[i].push_back(toInt(q));
    }
  auto overlap = [&](std::size_t a, std::size_t b) {
    if (!box[a].intersects(box[b])) return false;
    ClipperLib::Clipper clipper;
    clipper.AddPath(path[a], ClipperLib::ptSubject, true);
    clipper.AddPath(path[b], ClipperLib::ptClip, true);
    ClipperLib::Paths common;
    clipper.Execute(ClipperLib::ctIntersection, common, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    double area = 0.0;
    for (const auto& c : common) area += std::abs(ClipperLib::Area(c));
    return area > 1.0;  // square micrometres: more than rounding
  };
  std::vector<std::size_t> kept, moved;
  for (std::size_t i = 0; i < n; ++i) {
    bool clear = !(unplaced && (*unplaced)[i]);
    for (std::size_t j : kept) clear = clear && !overlap(i, j);
    (clear ? kept : moved).push_back(i);
  }
  if (moved.empty()) return 0;
  double far = -std::numeric_limits<double>::infinity();
  for (std::size_t j : kept) far = std::max(far, box[j].max().y());
  // Rows past the far end, left to right, each as deep as its deepest shape.
  double rowStart = (kept.empty() ? 0.0 : far + gapMm), x = 0.0, rowDepth = 0.0;
  for (std::size_t i : moved) {
    const Eigen::Vector2d size = box[i].sizes();
    if (x > 0.0 && x + size.x() > widthMm) rowStart += rowDepth + gapMm, x = 0.0, rowDepth = 0.0;
    placements[i].x += x - box[i].min().x();
    placements[i].y += rowStart - box[i].min().y();
    x += size.x() + gapMm;
    rowDepth = std::max(rowDepth, size.y());
  }
  return static_cast<int>(moved.size());
}

}  // namespace plush
