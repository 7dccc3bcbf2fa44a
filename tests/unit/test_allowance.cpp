// Seam allowance on outlines with known answers.
#include "PatternGeometry.h"
#include "pattern/SeamAllowance.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plush;

namespace {

double area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& u = p[k];
    const auto& v = p[(k + 1) % p.size()];
    a += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

double distanceToSquare(const Eigen::Vector2d& p, double side) {
  // Distance from p outside the square [0, side]^2 to it.
  const double dx = std::max({0.0, -p.x(), p.x() - side});
  const double dy = std::max({0.0, -p.y(), p.y() - side});
  return std::hypot(dx, dy);
}

}  // namespace

TEST(SeamAllowance, SquareGrowsByTheAllowanceWithRoundCorners) {
  const double side = 100, allowance = 6;
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  const auto cut = offsetOutline(square, allowance);
  ASSERT_GT(cut.size(), 8u);
  // Square, four strips and four quarter discs: side^2 + 4 side a + pi a^2.
  EXPECT_NEAR(area(cut), side * side + 4 * side * allowance + M_PI * allowance * allowance, 2.0);
  EXPECT_GT(area(cut), 0);  // counter-clockwise
  for (const auto& p : cut) EXPECT_NEAR(distanceToSquare(p, side), allowance, 0.06) << p.transpose();
}

TEST(SeamAllowance, NarrowSlitIsBridged) {
  // A U shape whose 4 mm gap closes under a 6 mm allowance: one outer loop.
  const std::vector<Eigen::Vector2d> u = {{0, 0}, {30, 0}, {30, 40}, {17, 40}, {17, 10}, {13, 10}, {13, 40}, {0, 40}};
  const auto cut = offsetOutline(u, 6);
  ASSERT_FALSE(cut.empty());
  // The whole 42 x 52 box less its four rounded corners: the slit is filled.
  EXPECT_NEAR(area(cut), 42.0 * 52.0 - 4 * (1 - M_PI / 4) * 36, 3.0);
}

// Where round joins meet, Clipper's offset can step back by micrometres (a
// 3 um edge turned back, its neighbours crossing: the dragon's piece P58
// shipped such a cut line). Wavy outlines with notches of every depth give
// cut lines that are simple, with no edge under 10 um.
TEST(SeamAllowance, CutLinesOfWavyOutlinesAreSimple) {
  int cuts = 0;
  for (int waves = 7; waves <= 61; waves += 6)
    for (double depth : {0.5, 1.5, 3.0, 5.5}) {
      std::vector<Eigen::Vector2d> outline;
      for (int k = 0; k < 720; ++k) {
        const double t = 2 * M_PI * k / 720;
        const double r = 40 + depth * std::sin(waves * t) + (k % 97 == 0 ? -7.3 : 0.0);
        outline.emplace_back(r * std::cos(t) + 0.1234 * k / 720, r * std::sin(t));
      }
      const auto cut = offsetOutline(outline, 6);
      ASSERT_GE(cut.size(), 3u);
      std::vector<plush::check::Point2> polygon;
      for (const auto& p : cut) polygon.push_back({std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});  // as pattern.json
      const auto self = plush::check::findSelfIntersection(polygon);
      EXPECT_FALSE(self.found) << waves << " waves " << depth << " deep: edges " << self.edgeA << ", " << self.edgeB;
      for (std::size_t k = 0; k < cut.size(); ++k)
        EXPECT_GE((cut[(k + 1) % cut.size()] - cut[k]).norm(), 0.0099) << waves << " waves " << depth << " deep";
      ++cuts;
    }
  EXPECT_EQ(cuts, 40);
}
