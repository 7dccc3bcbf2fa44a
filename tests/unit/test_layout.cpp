// Layout pieces on shapes with known answers: notches meet on the toy,
// consecutive seams merge, mirror images pair (and only they), grain lines
// follow the model's down, nesting never overlaps and stays on the fabric.
#include "mesh/Errors.h"
#include "pattern/GrainLine.h"
#include "pattern/Layout.h"
#include "pattern/MergeSeams.h"
#include "pattern/MirrorPairs.h"
#include "pattern/NarrowPieces.h"
#include "pattern/Nesting.h"
#include "pattern/Notches.h"
#include "pattern/PatternDrawing.h"
#include "pattern/SewingOrder.h"
#include "pattern/PieceShape.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace plush {
namespace {

// A piece from 2D points (outline = all of them, in order) with 3D = f(2D) and a triangle fan.
PatternPiece makePiece(const std::string& id, const std::vector<Eigen::Vector2d>& points,
                       const std::function<Eigen::Vector3d(const Eigen::Vector2d&)>& to3d) {
  PatternPiece piece;
  piece.id = piece.name = id;
  for (std::size_t k = 0; k < points.size(); ++k) {
    piece.vertices2d.push_back(points[k]);
    piece.vertices3d.push_back(to3d(points[k]));
    piece.outline.push_back(static_cast<int>(k));
    if (k >= 2) piece.triangles.push_back({0, static_cast<int>(k) - 1, static_cast<int>(k)});
  }
  return piece;
}

// Two 100 mm squares side by side on the toy: A's right edge is B's left edge,
// each split at its middle (an extreme point), so the shared cut is two seams.
Pattern twoSquares() {
  Pattern p;
  p.pieces.push_back(makePiece("P1", {{0, 0}, {100, 0}, {100, 50}, {100, 100}, {0, 100}},
                               [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); }));
  p.pieces.push_back(makePiece("P2", {{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 50}},
                               [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x() + 100, q.y(), 0); }));
  auto seam = [&](const std::string& id, int from0, int to0, int from1, int to1) {
    PatternSeam s;
    s.id = id;
    s.type = "structural";
    s.length3d = 50;
    PatternSeamSide a, b;
    a.piece = 0, a.outlineFrom = from0, a.outlineTo = to0, a.length2d = 50.0;
    b.piece = 1, b.outlineFrom = from1, b.outlineTo = to1, b.length2d = 50.0;
    s.sides = {a, b};
    p.seams.push_back(s);
  };
  seam("S1", 1, 2, 4, 0);  // lower half: A (100,0)->(100,50), B (0,50)->(0,0)
  seam("S2", 2, 3, 3, 4);  // upper half
  return p;
}

TEST(MergeSeams, ConsecutiveSeamsBetweenTheSamePiecesBecomeOne) {
  Pattern p = twoSquares();
  EXPECT_EQ(mergeConsecutiveSeams(p), 1);
  ASSERT_EQ(p.seams.size(), 1u);
  const PatternSeam& s = p.seams[0];
  EXPECT_EQ(s.id, "S1");
  EXPECT_DOUBLE_EQ(s.length3d, 100.0);
  EXPECT_EQ(s.sides[0].outlineFrom, 1);
  EXPECT_EQ(s.sides[0].outlineTo, 3);
  EXPECT_EQ(s.sides[1].outlineFrom, 3);
  EXPECT_EQ(s.sides[1].outlineTo, 0);
  EXPECT_DOUBLE_EQ(s.sides[1].length2d, 100.0);
  // Different kinds stay apart.
  Pattern q = twoSquares();
  q.seams[1].type = "segmentation";
  EXPECT_EQ(mergeConsecutiveSeams(q), 0);
}

TEST(Notches, BothSidesOfASeamCarryThemAtTheSamePointsOfTheToy) {
  Pattern p = twoSquares();
  mergeConsecutiveSeams(p);
  placeNotches(p, 40.0);
  const PatternSeam& s = p.seams[0];
  ASSERT_EQ(s.sides[0].notches.size(), 4u);  // 100 mm at most 40 apart: 0, 33.3, 66.7, 100
  ASSERT_EQ(s.sides[1].notches.size(), 4u);
  EXPECT_FALSE(s.sides[0].reversed);
  EXPECT_TRUE(s.sides[1].reversed);
  for (int k = 0; k < 4; ++k) {
    const PatternNotch& a = s.sides[0].notches[k];
    // Side 2's notches are sorted along side 2, which runs the other way.
    const PatternNotch& b = s.sides[1].notches[3 - k];
    EXPECT_NEAR(a.seamArc, 100.0 * k / 3, 1e-9);
    EXPECT_NEAR(b.seamArc, a.seamArc, 1e-9);
    // On the toy, A's right edge is x = 100; B's 2D (0, y) is 3D (100, y).
    EXPECT_NEAR((Eigen::Vector3d(a.at.x(), a.at.y(), 0) - Eigen::Vector3d(b.at.x() + 100, b.at.y(), 0)).norm(), 0.0,
                1e-9);
    EXPECT_NEAR(a.at.x(), 100.0, 1e-9);
    EXPECT_NEAR(b.at.x(), 0.0, 1e-9);
  }
  // Notches point out of their piece: +x on A's right edge, -x on B's left edge.
  EXPECT_NEAR(s.sides[0].notches[1].outward.x(), 1.0, 1e-9);
  EXPECT_NEAR(s.sides[1].notches[1].outward.x(), -1.0, 1e-9);
  // At a corner, between its two edges.
  EXPECT_NEAR(s.sides[0].notches[0].outward.x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(s.sides[0].notches[0].outward.y(), -std::sqrt(0.5), 1e-9);
  // Spacing 0: the ends only.
  placeNotches(p, 0.0);
  EXPECT_EQ(p.seams[0].sides[0].notches.size(), 2u);
}

// A square with a V dart cut into its top edge, tip at (50, 60).
TEST(Darts, AVDartGetsItsCentreLineAndIsSewnFirst) {
  Pattern p;
  p.pieces.push_back(makePiece("P1", {{0, 0}, {100, 0}, {100, 100}, {60, 100}, {50, 60}, {40, 100}, {0, 100}},
                               [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); }));
  PatternSeam dart;
  dart.id = "S1";
  dart.type = "dart";
  PatternSeamSide into, out;
  into.outlineFrom = 3, into.outlineTo = 4, into.length2d = std::hypot(10.0, 40.0);
  out.outlineFrom = 4, out.outlineTo = 5, out.length2d = into.length2d;
  dart.sides = {into, out};
  PatternSeam rest;  // the rest of the outline, sewn to another piece not modelled here
  rest.id = "S2";
  rest.type = "structural";
  PatternSeamSide around;
  around.outlineFrom = 5, around.outlineTo = 3, around.length2d = 380.0;
  rest.sides = {around};
  p.seams = {dart, rest};
  EXPECT_EQ(dartSideIntoTip(p.seams[0]), 0);
  EXPECT_EQ(dartSideIntoTip(p.seams[1]), -1);
  const PatternDrawing d = fabricDrawing(p);
  ASSERT_EQ(d.pieces.size(), 1u);
  std::vector<const DrawPath*> internal;
  for (const auto& path : d.pieces[0].paths)
    if (path.layer == DrawLayer::Internal) internal.push_back(&path);
  ASSERT_EQ(internal.size(), 1u);
  EXPECT_NEAR((internal[0]->points.front() - Eigen::Vector2d(50, 60)).norm(), 0.0, 1e-9);  // from the tip
  EXPECT_NEAR((internal[0]->points.back() - Eigen::Vector2d(50, 100)).norm(), 0.0, 1e-9);  // to the mouth
  for (const auto& q : internal[0]->points) EXPECT_NEAR(q.x(), 50.0, 1e-9);               // on the bisector
  planSewing(p, Eigen::Vector3d::UnitY());
  ASSERT_FALSE(p.sewingOrder.empty());
  EXPECT_EQ(p.sewingOrder.front().seam, 0);
  EXPECT_EQ(p.sewingOrder.front().note, "dart on P1");
}

std::vector<Eigen::Vector2d> transformed(std::vector<Eigen::Vector2d> points, double degrees, Eigen::Vector2d shift,
                                         bool mirror, double scale = 1.0) {
  const double a = degrees * M_PI / 180;
  for (auto& p : points) {
    if (mirror) p.x() = -p.x();
    p = scale * Eigen::Vector2d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()) + shift;
  }
  if (mirror) std::reverse(points.begin(), points.end());  // counter-clockwise again
  return points;
}

TEST(MirrorPairs, OnlyAMirrorImagePairs) {
  // An arm-like piece with no symmetry of its own, densely sampled.
  std::vector<Eigen::Vector2d> arm;
  for (int i = 0; i < 90; ++i) {
    const double t = 2 * M_PI * i / 90;
    arm.emplace_back(80 * std::cos(t) + 15 * std::cos(2 * t), 35 * std::sin(t) + 10 * std::sin(3 * t) + 5 * std::cos(t));
  }
  ASSERT_GT(polygonArea(arm), 0);
  auto flat = [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); };
  Pattern p;
  p.pieces.push_back(makePiece("P1", arm, flat));
  p.pieces.push_back(makePiece("P2", transformed(arm, 0, {0, 0}, false, 1.04), flat));    // 4 % larger
  p.pieces.push_back(makePiece("P3", transformed(arm, 37, {300, 50}, false), flat));      // turned, not mirrored
  p.pieces.push_back(makePiece("P4", transformed(arm, 111, {-200, 80}, true), flat));     // mirrored and turned
  // Resampled from another start vertex: pairing must not depend on where outlines begin.
  std::rotate(p.pieces[3].outline.begin(), p.pieces[3].outline.begin() + 17, p.pieces[3].outline.end());
  EXPECT_EQ(findMirrorPairs(p, 1.5), 1);
  EXPECT_EQ(p.pieces[3].mirrorOf, "P1");
  EXPECT_EQ(p.pieces[1].mirrorOf, "");
  EXPECT_EQ(p.pieces[2].mirrorOf, "");
}

TEST(GrainLine, FollowsTheModelsDownAndFallsBackToTheLongAxis) {
  const std::vector<Eigen::Vector2d> rectangle{{0, 0}, {200, 0}, {200, 50}, {0, 50}};
  const Eigen::Vector3d down(0, -1, 0);
  // Upright: 2D y is 3D y.
  PatternPiece upright = makePiece("P1", rectangle, [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 7); });
  EXPECT_NEAR((grainDirection(upright, down) - Eigen::Vector2d(0, -1)).norm(), 0.0, 1e-9);
  // Flattened turned by 90 degrees: 3D = (2D y, -2D x): down is 2D +x... (3D y = -x).
  PatternPiece turned = makePiece("P2", rectangle, [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.y(), -q.x(), 0); });
  EXPECT_NEAR((grainDirection(turned, down) - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-9);
  // Lying flat (a foot sole): down is its normal; the grain runs along its 200 mm.
  PatternPiece sole = makePiece("P3", rectangle, [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), 0, q.y()); });
  EXPECT_NEAR(std::abs(grainDirection(sole, down).x()), 1.0, 1e-9);
}

// The width of a w x t rectangle across a grain turned by `degrees` from its short side.
double rectangleAcross(double w, double t, double degrees) {
  const double a = degrees * M_PI / 180.0;
  return w * std::abs(std::cos(a)) + t * std::abs(std::sin(a));
}

TEST(GrainLine, AWidePieceTurnsItsGrainByTheLeastAngleThatFitsTheFabric) {
  const std::vector<Eigen::Vector2d> strip{{0, 0}, {1000, 0}, {1000, 100}, {0, 100}};
  const Eigen::Vector2d down(0, -1);  // across it: the strip's 1000 mm
  const double turn = grainTurnToFit(strip, down, 800.0);
  ASSERT_TRUE(std::isfinite(turn));
  EXPECT_LE(rectangleAcross(1000, 100, turn), 800.0);
  EXPECT_GT(rectangleAcross(1000, 100, std::abs(turn) - 1), 800.0);  // one degree less does not fit
  EXPECT_GT(std::abs(turn), 30.0);
  EXPECT_EQ(grainTurnToFit(strip, down, 1000.0), 0.0);                 // fits as it is
  EXPECT_TRUE(std::isnan(grainTurnToFit({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}, down, 800.0)));
}

TEST(Layout, APieceWiderThanTheFabricAcrossItsGrainIsLaidOnItWithItsGrainTurned) {
  Pattern pattern;
  pattern.pieces.push_back(makePiece("P1", {{0, 0}, {1000, 0}, {1000, 100}, {0, 100}},
                                     [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); }));
  LayoutOptions options;
  options.sizeMm = 1000.0;  // no scaling
  options.allowanceMm = 0.0;
  options.fabricWidthMm = 800.0;
  ASSERT_NO_THROW(layoutPattern(pattern, options));
  const PatternPiece& piece = pattern.pieces[0];
  EXPECT_NE(piece.grainTurnDeg, 0.0);
  EXPECT_NEAR(piece.grain.norm(), 1.0, 1e-12);
  const double a = piece.placement.rotationDeg * M_PI / 180.0;
  for (const auto& p : piece.vertices2d) {
    const double x = std::cos(a) * p.x() - std::sin(a) * p.y() + piece.placement.x;
    EXPECT_GE(x, -1e-6);
    EXPECT_LE(x, 800.0 + 1e-6);
  }
  // The grain arrow points down the fabric (-y) as placed.
  EXPECT_NEAR(std::sin(a) * piece.grain.x() + std::cos(a) * piece.grain.y(), -1.0, 1e-6);
  // Too wide at any turn: refused, as before.
  Pattern square;
  square.pieces.push_back(makePiece("P1", {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}},
                                    [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); }));
  EXPECT_THROW(layoutPattern(square, options), InvalidInput);
}

// The fabric's room in model units: at 300 mm a 2-unit model is 150 mm a
// unit, and 1100 mm fabric less the gap and twice the allowance leaves
// 1085 mm; by height, the extent along up sets the scale. A fabric narrower
// than the toy has no room to cut pieces for.
TEST(Layout, FabricRoomAcrossIsTheFabricInModelUnitsWhenItTakesTheToy) {
  const std::vector<Eigen::Vector3d> box = {{0, 0, 0}, {2, 0.5, 0}, {1, 0.25, 1}};
  LayoutOptions options;  // 300 mm, 1100 mm fabric, 6 mm allowance, 3 mm gap
  EXPECT_NEAR(fabricRoomAcross(box, options), 1085.0 / 150.0, 1e-12);
  options.heightMm = 100.0;  // 0.5 units up: 200 mm a unit, 400 mm long
  EXPECT_NEAR(fabricRoomAcross(box, options), 1085.0 / 200.0, 1e-12);
  options.fabricWidthMm = 400.0;  // 385 mm of room, less than the 400 mm toy
  EXPECT_TRUE(std::isinf(fabricRoomAcross(box, options)));
  options.heightMm = 0.0;  // 300 mm toy
  EXPECT_NEAR(fabricRoomAcross(box, options), 385.0 / 150.0, 1e-12);
}

// A piece fits when its cut outline, in a grain turn, leaves the gap; a
// square too wide at every turn does not; without a pile, only the nesting's
// own rotations count.
TEST(Layout, APieceFitsAcrossTheFabricInSomeTurnOrNot) {
  const auto flat = [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0); };
  const PatternPiece strip = makePiece("P1", {{0, 0}, {1000, 0}, {1000, 100}, {0, 100}}, flat);
  const PatternPiece square = makePiece("P2", {{0, 0}, {500, 0}, {500, 500}, {0, 500}}, flat);
  LayoutOptions options;
  options.allowanceMm = 10.0;
  options.fabricWidthMm = 600.0;
  EXPECT_TRUE(fitsAcrossFabric(strip, 1.0, options));    // turned: 120 mm with its allowance
  EXPECT_TRUE(fitsAcrossFabric(square, 1.0, options));   // 520 + 3 <= 600
  EXPECT_FALSE(fitsAcrossFabric(square, 1.2, options));  // 620 mm
  options.rotations = NestRotations::Quarter;
  const PatternPiece diamond = makePiece("P3", {{0, -300}, {300, 0}, {0, 300}, {-300, 0}}, flat);
  options.fabricWidthMm = 560.0;  // the diamond is 600 mm across at 0 and 90 degrees, 424 turned by 45
  EXPECT_FALSE(fitsAcrossFabric(diamond, 1.0, options));
  options.rotations = NestRotations::Free;  // 45 degrees is one of its 15-degree steps
  EXPECT_TRUE(fitsAcrossFabric(diamond, 1.0, options));
}

// Squares hardly narrower than the fabric: libnest2d's placer finds no room
// for all but the first beside the pile (it threw "could not place piece",
// an internal failure, for a 300 mm cube on 340 mm fabric). They go in rows
// past it, on the fabric and apart.
TEST(Nesting, PiecesThePlacerFindsNoRoomForGoInRowsPastTheOthers) {
  std::vector<std::vector<Eigen::Vector2d>> shapes;
  const std::vector<double> sides = {310.0, 300.0, 300.0, 200.0};
  for (double side : sides) shapes.push_back({{0, 0}, {side, 0}, {side, side}, {0, side}});
  NestOptions options;
  options.widthMm = 340.0;
  options.rotations = NestRotations::Fixed;
  options.fixedRotationDeg = {0, 0, 0, 0};
  NestResult result;
  ASSERT_NO_THROW(result = nestShapes(shapes, options));
  EXPECT_GT(result.unplaced, 0);  // what this test is about: the placer's misses
  std::vector<Eigen::AlignedBox2d> boxes;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const NestPlacement& p = result.placements[i];
    EXPECT_NEAR(p.rotationDeg, 0.0, 1e-9);
    Eigen::AlignedBox2d box(Eigen::Vector2d(p.x, p.y), Eigen::Vector2d(p.x + sides[i], p.y + sides[i]));
    EXPECT_GE(box.min().x(), -1e-6);
    EXPECT_LE(box.max().x(), options.widthMm + 1e-6);
    EXPECT_GE(box.min().y(), -1e-6);
    EXPECT_LE(box.max().y(), result.lengthMm + 1e-6);
    for (const auto& other : boxes) EXPECT_FALSE(box.intersection(other).volume() > 0) << i;
    boxes.push_back(box);
  }
}

TEST(Nesting, PiecesNeverOverlapAndStayOnTheFabric) {
  std::vector<std::vector<Eigen::Vector2d>> shapes;
  for (int i = 0; i < 14; ++i) {
    const double w = 60 + 23 * (i % 5), h = 40 + 31 * (i % 3);
    // Concave L shapes and notched blocks.
    if (i % 2) shapes.push_back({{0, 0}, {w, 0}, {w, 0.4 * h}, {0.4 * w, 0.4 * h}, {0.4 * w, h}, {0, h}});
    else shapes.push_back({{0, 0}, {w, 0}, {w, h}, {0.5 * w, 0.6 * h}, {0, h}});
  }
  shapes.push_back({{0, 0}, {20, 0}, {20, 398}, {0, 398}});  // only fits standing
  NestOptions options;
  options.widthMm = 400;
  options.gapMm = 3;
  const NestResult r = nestShapes(shapes, options);
  std::vector<std::vector<Eigen::Vector2d>> placed;
  double area = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const NestPlacement& p = r.placements[i];
    placed.push_back(transformed(shapes[i], p.rotationDeg, {p.x, p.y}, false));
    area += polygonArea(shapes[i]);
    for (const auto& q : placed.back()) {
      EXPECT_GE(q.x(), -1e-6) << i;
      EXPECT_LE(q.x(), options.widthMm + 1e-6) << i;
      EXPECT_GE(q.y(), -1e-6) << i;
      EXPECT_LE(q.y(), r.lengthMm + 1e-6) << i;
    }
  }
  // Apart by the gap: no vertex of one inside or near another.
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = 0; j < placed.size(); ++j) {
      if (i == j) continue;
      for (const auto& q : placed[i]) {
        EXPECT_FALSE(insidePolygon(placed[j], q)) << i << " in " << j;
        EXPECT_GE(distanceToBoundary(placed[j], q), options.gapMm - 0.01) << i << " near " << j;
      }
    }
  EXPECT_NEAR(r.use, area / (options.widthMm * r.lengthMm), 1e-9);
  EXPECT_GT(r.use, 0.3);
  // Fixed rotations (a pile): each shape keeps the one it is given.
  NestOptions fixed = options;
  fixed.rotations = NestRotations::Fixed;
  for (std::size_t i = 0; i < shapes.size(); ++i) fixed.fixedRotationDeg.push_back(i == shapes.size() - 1 ? 90.0 : 30.0 * i);
  EXPECT_THROW(nestShapes(shapes, fixed), InvalidInput);  // the 398 mm strip lies across the 400 mm fabric
  fixed.fixedRotationDeg.back() = 0.0;
  const NestResult kept = nestShapes(shapes, fixed);
  for (std::size_t i = 0; i < shapes.size(); ++i)
    EXPECT_NEAR(std::remainder(kept.placements[i].rotationDeg - fixed.fixedRotationDeg[i], 360.0), 0.0, 1e-6) << i;
  // Too wide in every rotation: a clear error, not a layout off the fabric.
  options.widthMm = 100;
  try {
    nestShapes({{{0, 0}, {150, 0}, {150, 120}, {0, 120}}}, options);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("120 mm wide at its narrowest"), std::string::npos) << e.what();
  }
}

// Shapes placed over one another (as libnest2d once placed two of the
// cheese's 127 pieces) are moved past the others, in rows, keeping their
// rotations; shapes clear of all before them stay.
TEST(Nesting, OverlappingShapesAreMovedPastTheOthers) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {50, 0}, {50, 50}, {0, 50}};
  const std::vector<std::vector<Eigen::Vector2d>> shapes(4, square);
  // 0 and 1 apart; 2 over 0 (turned 45 degrees); 3 over 1.
  std::vector<NestPlacement> placements = {{0, 0, 0}, {100, 0, 0}, {25, 25, 45}, {120, 10, 0}};
  const std::vector<NestPlacement> before = placements;
  EXPECT_EQ(moveOverlapsApart(shapes, placements, 200, 3), 2);
  for (int i : {0, 1}) {
    EXPECT_EQ(placements[i].x, before[i].x);
    EXPECT_EQ(placements[i].y, before[i].y);
  }
  std::vector<std::vector<Eigen::Vector2d>> placed;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_EQ(placements[i].rotationDeg, before[i].rotationDeg) << i;
    placed.push_back(transformed(shapes[i], placements[i].rotationDeg, {placements[i].x, placements[i].y}, false));
  }
  for (std::size_t i = 2; i < placed.size(); ++i)
    for (const auto& q : placed[i]) {
      EXPECT_GE(q.y(), 50 + 3 - 1e-9) << i;  // past the far end of 0 and 1, by the gap
      EXPECT_GE(q.x(), -1e-9) << i;
      EXPECT_LE(q.x(), 200 + 1e-9) << i;
      for (std::size_t j = 0; j < placed.size(); ++j) {
        if (j != i) {
          EXPECT_FALSE(insidePolygon(placed[j], q)) << i << " in " << j;
        }
      }
    }
  EXPECT_EQ(moveOverlapsApart(shapes, placements, 200, 3), 0);  // nothing left to move
}

// The first (largest) piece starts in the middle of the bin: a piece taller
// than all the others together once left them no room ("nesting could not
// place piece 2": the teddy in two pieces, cube.off, fandisk.off and nine
// more samples).
TEST(Nesting, AFirstPieceTallerThanTheRestLeavesRoomForThem) {
  const std::vector<std::vector<Eigen::Vector2d>> shapes = {
      {{0, 0}, {470, 0}, {470, 700}, {0, 700}}, {{0, 0}, {260, 0}, {260, 410}, {0, 410}}};
  // Turned by 75-105 degrees (a grain along the piece's width), the first
  // piece is 700 mm wide and failed; 0 degrees always worked.
  for (double turn : {0.0, 75.0, 90.0, 105.0}) {
    NestOptions options;
    options.widthMm = 1100;
    options.rotations = NestRotations::Fixed;
    options.fixedRotationDeg = {turn, 0.0};
    NestResult r;
    ASSERT_NO_THROW(r = nestShapes(shapes, options)) << turn;
    const auto a = transformed(shapes[0], r.placements[0].rotationDeg, {r.placements[0].x, r.placements[0].y}, false);
    const auto b = transformed(shapes[1], r.placements[1].rotationDeg, {r.placements[1].x, r.placements[1].y}, false);
    for (const auto& q : b) EXPECT_FALSE(insidePolygon(a, q)) << turn;
    for (const auto& q : a) EXPECT_FALSE(insidePolygon(b, q)) << turn;
    EXPECT_LE(r.lengthMm, 700 + 410 + options.gapMm + 1e-6) << turn;
  }
}

// A piece nowhere twice its seam allowance across cannot be sewn: of a
// 100 mm square and strips 8, 5.5 and 4 mm wide (turned 30 degrees, so no
// width lies along an axis), at a 6 mm allowance the three strips are
// named, the narrowest first, with their widths; at 2.6 mm (5.2 mm across)
// only the 4 mm one; with no allowance the 5 mm floor names it too; and an
// L of two 4 mm arms 60 mm long, whose hull is wide, is named as well.
TEST(NarrowPieces, PiecesNowhereTwiceTheAllowanceAcrossAreNamedNarrowestFirst) {
  const Eigen::Rotation2Dd turn(M_PI / 6);
  auto polygon = [&](std::vector<Eigen::Vector2d> points) {
    for (auto& p : points) p = turn * p;
    return points;
  };
  auto rectangle = [&](double w, double h) { return polygon({{0, 0}, {w, 0}, {w, h}, {0, h}}); };
  auto flat = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 0.0); };
  Pattern p;
  p.pieces.push_back(makePiece("P1", rectangle(100, 100), flat));
  p.pieces.push_back(makePiece("P2", rectangle(8, 40), flat));
  p.pieces.push_back(makePiece("P3", rectangle(40, 4), flat));
  p.pieces.push_back(makePiece("P4", rectangle(5.5, 40), flat));
  p.layout.allowanceMm = 6;
  std::vector<NarrowPiece> narrow = piecesTooNarrowToSew(p);
  ASSERT_EQ(narrow.size(), 3u);
  EXPECT_EQ(narrow[0].id, "P3");
  EXPECT_NEAR(narrow[0].widestMm, 4.0, 0.02);
  EXPECT_EQ(narrow[1].id, "P4");
  EXPECT_NEAR(narrow[1].widestMm, 5.5, 0.02);
  EXPECT_EQ(narrow[2].id, "P2");
  EXPECT_NEAR(narrow[2].widestMm, 8.0, 0.02);
  p.layout.allowanceMm = 2.6;
  narrow = piecesTooNarrowToSew(p);
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_EQ(narrow[0].id, "P3");
  p.layout.allowanceMm = 0;
  narrow = piecesTooNarrowToSew(p);
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_EQ(narrow[0].id, "P3");
  p.pieces = {makePiece("L", polygon({{0, 0}, {60, 0}, {60, 4}, {4, 4}, {4, 60}, {0, 60}}), flat)};
  p.layout.allowanceMm = 6;
  narrow = piecesTooNarrowToSew(p);
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_LT(narrow[0].widestMm, 6.0);  // the corner square's diagonal circle, at most 4 * (2 - sqrt 2) * 2
}

// The sheets say it on the piece too: a maker cutting from the printout
// may never see the CLI's warning.
TEST(NarrowPieces, TheSheetsMarkThePiecesTooNarrowToSew) {
  auto flat = [](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), 0.0); };
  Pattern p;
  p.pieces.push_back(makePiece("P1", {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, flat));
  p.pieces.push_back(makePiece("P2", {{0, 0}, {40, 0}, {40, 4}, {0, 4}}, flat));
  p.layout.allowanceMm = 6;
  for (const PatternDrawing& d : {fabricDrawing(p), printDrawing(p)}) {
    ASSERT_EQ(d.pieces.size(), 2u);
    for (const DrawnPiece& piece : d.pieces) {
      std::vector<std::string> notes;
      for (const DrawText& t : piece.texts)
        if (t.kind == "note") notes.push_back(t.text);
      if (piece.id == "P2") {
        ASSERT_EQ(notes.size(), 1u);
        EXPECT_EQ(notes[0], "too narrow to sew (4.0 mm)");
      } else {
        EXPECT_TRUE(notes.empty());
      }
    }
  }
  const std::vector<std::string> sheet = sewingSheet(p);
  EXPECT_NE(std::find(sheet.begin(), sheet.end(),
                      "  P2: cut 1, 0.0 cm2; too narrow to sew at this size (4.0 mm at its widest)"),
            sheet.end());
  EXPECT_NE(std::find(sheet.begin(), sheet.end(), "  P1: cut 1, 0.0 cm2"), sheet.end());
  p.pieces[1].grainTurnDeg = 90;  // both notes, one under the other
  std::vector<const DrawText*> notes;
  const PatternDrawing turned = fabricDrawing(p);
  for (const DrawText& t : turned.pieces[1].texts)
    if (t.kind == "note") notes.push_back(&t);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0]->text, "grain turned 90 deg to fit the fabric");
  EXPECT_EQ(notes[1]->text, "too narrow to sew (4.0 mm)");
  EXPECT_GT((notes[0]->at - notes[1]->at).norm(), 1.2 * notes[0]->heightMm);
  p.pieces[1].grainTurnDeg = 0;
  p.layout.allowanceMm = 1;  // 5 mm is the least anyone cuts: still too narrow
  EXPECT_EQ(fabricDrawing(p).pieces[1].texts.back().text, "too narrow to sew (4.0 mm)");
  p.pieces[1] = makePiece("P2", {{0, 0}, {40, 0}, {40, 6}, {0, 6}}, flat);
  for (const DrawText& t : fabricDrawing(p).pieces[1].texts) EXPECT_NE(t.kind, "note");
}


}  // namespace
}  // namespace plush
