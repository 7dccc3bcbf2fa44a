// Conformal factor and extreme points on shapes whose tips are known.
#include "Shapes.h"
#include "fields/ConformalFactor.h"
#include "fields/ExtremePoints.h"
#include "mesh/MeshTopology.h"

#include <gtest/gtest.h>

using namespace plush;

namespace {
double range(const Eigen::VectorXd& u) { return u.maxCoeff() - u.minCoeff(); }

std::vector<ExtremePoint> protrusions(const TriMesh& mesh, const Eigen::VectorXd& u) {
  std::vector<ExtremePoint> out;
  for (const auto& e : findExtremePoints(buildTopology(mesh), u))
    if (e.protrusion) out.push_back(e);
  return out;
}
}  // namespace

TEST(ConformalFactor, SphereIsNearlyConstantComparedWithEllipsoid) {
  for (int level : {4, 5}) {
    const TriMesh sphere = shapes::icosphere(level, 1.0);
    const TriMesh ellipsoid = shapes::ellipsoid(level, 3.0, 1.0, 1.0);
    const double sphereRange = range(computeConformalFactor(sphere));
    const double ellipsoidRange = range(computeConformalFactor(ellipsoid));
    EXPECT_LT(sphereRange, 0.1 * ellipsoidRange) << "level " << level;
  }
}

TEST(ConformalFactor, MeanIsZeroAndTipsAreMinima) {
  const TriMesh ellipsoid = shapes::ellipsoid(4, 3.0, 1.0, 1.0);
  const Eigen::VectorXd u = computeConformalFactor(ellipsoid);
  int tip = 0, waist = 0;
  for (int v = 0; v < ellipsoid.numVertices(); ++v) {
    if (ellipsoid.positions[v].x() > ellipsoid.positions[tip].x()) tip = v;
    if (std::abs(ellipsoid.positions[v].x()) < std::abs(ellipsoid.positions[waist].x())) waist = v;
  }
  EXPECT_LT(u[tip], u[waist]);
  EXPECT_NEAR(u[tip], u.minCoeff(), 1e-9 + 0.02 * range(u));
}

TEST(ExtremePoints, SphereHasNoProtrusion) {
  for (int level : {3, 4, 5}) {
    const TriMesh sphere = shapes::icosphere(level, 1.0);
    EXPECT_TRUE(protrusions(sphere, computeConformalFactor(sphere)).empty()) << "level " << level;
  }
}

TEST(ExtremePoints, EllipsoidHasExactlyTwoProtrusionsAtTheLongAxisTips) {
  for (int level : {4, 5}) {
    const TriMesh ellipsoid = shapes::ellipsoid(level, 3.0, 1.0, 1.0);
    const double edge = shapes::meanEdgeLength(ellipsoid);
    const auto tips = protrusions(ellipsoid, computeConformalFactor(ellipsoid));
    ASSERT_EQ(tips.size(), 2u) << "level " << level;
    bool plus = false, minus = false;
    for (const auto& t : tips) {
      const Eigen::Vector3d& p = ellipsoid.positions[t.vertex];
      plus |= (p - Eigen::Vector3d(3, 0, 0)).norm() <= 2 * edge;
      minus |= (p - Eigen::Vector3d(-3, 0, 0)).norm() <= 2 * edge;
    }
    EXPECT_TRUE(plus && minus) << "level " << level;
  }
}

TEST(ExtremePoints, StarOfSixCapsulesHasSixTips) {
  const double arm = 1.0, radius = 0.22;
  const TriMesh star = shapes::capsuleStar(arm, radius, 0.04);
  const auto tips = protrusions(star, computeConformalFactor(star));
  ASSERT_EQ(tips.size(), 6u);
  int covered = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d tip = Eigen::Vector3d::Zero();
      tip[axis] = sign * (arm + radius);
      for (const auto& t : tips)
        if ((star.positions[t.vertex] - tip).norm() < radius) { ++covered; break; }
    }
  EXPECT_EQ(covered, 6);
}

TEST(ExtremePoints, KeepsAtMostTheRequestedNumberStrongestFirst) {
  const TriMesh ellipsoid = shapes::ellipsoid(4, 3.0, 1.0, 1.0);
  const Eigen::VectorXd u = computeConformalFactor(ellipsoid);
  ExtremePointOptions options;
  options.maxCount = 1;
  const auto one = findExtremePoints(buildTopology(ellipsoid), u, options);
  ASSERT_EQ(one.size(), 1u);
  const auto all = findExtremePoints(buildTopology(ellipsoid), u);
  for (const auto& e : all) EXPECT_LE(std::abs(e.value), std::abs(one[0].value) + 1e-12);
}

// A sphere covered in bumps has more strict extrema than a toy has tips
// worth a seam: by default at most 48 are kept, the strongest.
TEST(ExtremePoints, DefaultKeepsAtMost48OnABumpyShape) {
  const TriMesh bumpy = shapes::starShaped(
      [](const Eigen::Vector3d& p) {
        const Eigen::Vector3d d = p.normalized();
        return p.norm() - (1.0 + 0.12 * std::sin(9 * d.x()) * std::sin(9 * d.y()) * std::sin(9 * d.z()));
      },
      1.5, 0.03, 6);
  const MeshTopology topo = buildTopology(bumpy);
  const Eigen::VectorXd u = computeConformalFactor(bumpy);
  ExtremePointOptions many;
  many.maxCount = 100000;
  const auto all = findExtremePoints(topo, u, many);
  ASSERT_GT(all.size(), 48u) << "the shape should have more extrema than the default keeps";
  const auto kept = findExtremePoints(topo, u);
  ASSERT_EQ(kept.size(), 48u);
  for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_EQ(kept[k].vertex, all[k].vertex);  // the strongest
}
