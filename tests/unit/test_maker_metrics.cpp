// The maker metrics on pieces made in code, whose figures are known: a
// square (Q = pi / 4, turning 1, its own mirror image), an L (turning 1.5),
// a trapezoid and its mirror image (a pair), a strip too narrow to sew, and
// a piece whose model is 10 % larger than its flat shape (stretch 0.1).
#include "pattern/MakerMetrics.h"
#include "pattern/MergeNarrowPieces.h"
#include "pattern/MirrorPairs.h"
#include "pattern/PieceShape.h"

#include <gtest/gtest.h>

#include <cmath>

namespace plush {
namespace {

// A flat piece with the outline `corners` (counter-clockwise, convex or
// star-shaped from its first corner), its model the same shape times
// `modelScale` in the z = 0 plane.
PatternPiece piece(const std::string& id, const std::vector<Eigen::Vector2d>& corners, double modelScale = 1.0) {
  PatternPiece p;
  p.id = id;
  p.vertices2d = corners;
  for (const auto& c : corners) p.vertices3d.emplace_back(modelScale * c.x(), modelScale * c.y(), 0.0);
  for (int k = 0; k < static_cast<int>(corners.size()); ++k) p.outline.push_back(k);
  for (int k = 1; k + 1 < static_cast<int>(corners.size()); ++k) p.triangles.push_back({0, k, k + 1});
  p.areaMm2 = polygonArea(corners);
  p.grain = Eigen::Vector2d::UnitY();
  return p;
}

const std::vector<Eigen::Vector2d> kSquare = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
// An L of two 100 x 40 arms, from its outer corner: a fan from (0, 0) covers it.
const std::vector<Eigen::Vector2d> kL = {{0, 0}, {100, 0}, {100, 40}, {40, 40}, {40, 100}, {0, 100}};
const std::vector<Eigen::Vector2d> kTrapezoid = {{0, 0}, {100, 0}, {60, 50}, {0, 50}};

std::vector<Eigen::Vector2d> mirrored(std::vector<Eigen::Vector2d> corners) {
  for (auto& c : corners) c.x() = 200.0 - c.x();
  return {corners.rbegin(), corners.rend()};
}

TEST(MakerMetrics, ASquareHasTheQuotientOfASquareTurnsOnceAndIsItsOwnMirror) {
  const PieceMakerFigures f = pieceMakerFigures(piece("P1", kSquare), 1.5);
  EXPECT_NEAR(f.q, M_PI / 4, 0.01);
  EXPECT_NEAR(f.turning, 1.0, 1e-9);
  EXPECT_TRUE(f.selfSymmetric);
}

TEST(MakerMetrics, AnLTurnsOneAndAHalfTimes) {
  const PieceMakerFigures f = pieceMakerFigures(piece("P1", kL), 1.5);
  // Five corners turn left by a quarter, one right by a quarter.
  EXPECT_NEAR(f.turning, 1.5, 1e-9);
  // Area 6400 mm^2, perimeter 400 mm.
  EXPECT_NEAR(f.q, 4 * M_PI * 6400 / (400.0 * 400.0), 0.01);
}

TEST(MakerMetrics, ATrapezoidIsNotItsOwnMirrorButPairsWithItsMirrorImage) {
  EXPECT_FALSE(pieceMakerFigures(piece("P1", kTrapezoid), 1.5).selfSymmetric);
  Pattern pattern;
  pattern.pieces = {piece("P1", kTrapezoid), piece("P2", mirrored(kTrapezoid)), piece("P3", kSquare)};
  ASSERT_EQ(findMirrorPairs(pattern, 1.5), 1);
  measureForMaker(pattern, 1.5);
  const double pair = 2 * polygonArea(kTrapezoid), total = pair + 10000.0;
  EXPECT_NEAR(pattern.maker.mirroredShare, pair / total, 1e-12);
  EXPECT_NEAR(pattern.maker.selfSymmetricShare, 10000.0 / total, 1e-12);
  EXPECT_EQ(pattern.maker.drawings, 2);
  EXPECT_NEAR(pattern.maker.minQ, pieceMakerFigures(pattern.pieces[0], 1.5).q, 1e-3);
  EXPECT_NEAR(pattern.maker.maxTurning, 1.0, 1e-9);
}

TEST(MakerMetrics, StretchIsTheModelsLengthOverTheFabricsAndNarrowStripsAreCounted) {
  Pattern pattern;
  pattern.layout.allowanceMm = 6.0;
  pattern.pieces = {piece("P1", kSquare, 1.1), piece("P2", {{0, 0}, {100, 0}, {100, 4}, {0, 4}}, 1.1)};
  measureForMaker(pattern, 1.5);
  EXPECT_NEAR(pattern.maker.stretchAlong, 0.1, 1e-9);
  EXPECT_NEAR(pattern.maker.stretchAcross, 0.1, 1e-9);
  EXPECT_EQ(pattern.maker.narrowPieces, 1);  // the 4 mm strip: nowhere 12 mm across
  Pattern flat;
  flat.pieces = {piece("P1", kSquare)};
  measureForMaker(flat, 1.5);
  EXPECT_NEAR(flat.maker.stretchAlong, 0.0, 1e-12);
  EXPECT_EQ(flat.maker.narrowPieces, 0);
}

}  // namespace
// Specks are judged against all pieces' area: beside two 100 mm squares, a
// 0.01 mm^2 triangle (under 1e-6 of 20,000 mm^2) and a 50 mm x 0.1 mm strip
// (2 area / perimeter 0.1 mm, under 2e-3 of 141 mm) are specks; a 5 mm
// square and a 50 mm x 2 mm strip are not.
TEST(Specks, ATinyPieceAndANeedleAreSpecksASmallSquareAndAStripAreNot) {
  Pattern pattern;
  pattern.pieces = {piece("A", kSquare), piece("B", kSquare), piece("tiny", {{0, 0}, {0.2, 0}, {0, 0.1}}),
                    piece("needle", {{0, 0}, {50, 0}, {50, 0.1}, {0, 0.1}}),
                    piece("small", {{0, 0}, {5, 0}, {5, 5}, {0, 5}}),
                    piece("strip", {{0, 0}, {50, 0}, {50, 2}, {0, 2}})};
  EXPECT_EQ(speckPieceIndices(pattern), (std::vector<int>{2, 3}));
}

}  // namespace plush
