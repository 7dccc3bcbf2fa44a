// Spherical map by conformalized mean curvature flow, and point location on
// the sphere, on shapes whose answers are known.
#include "Shapes.h"
#include "mesh/Errors.h"
#include "templates/SphericalMap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace plush;

namespace {

double sphereArea(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& u) {
  double sum = 0;
  for (const auto& t : mesh.triangles) sum += sphericalTriangleArea(u[t[0]], u[t[1]], u[t[2]]);
  return sum;
}

int farthestAlong(const TriMesh& mesh, const Eigen::Vector3d& axis) {
  int best = 0;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (mesh.positions[v].dot(axis) > mesh.positions[best].dot(axis)) best = v;
  return best;
}

double diagonal(const TriMesh& mesh) {
  Eigen::Vector3d lo = mesh.positions[0], hi = mesh.positions[0];
  for (const auto& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

// The capsule of Shapes.h lies along z; turned (x, y, z) -> (z, x, y) to lie along x.
TriMesh capsuleAlongX() {
  TriMesh m = shapes::capsule(1.0, 0.35, 0.06);
  for (auto& p : m.positions) p = Eigen::Vector3d(p.z(), p.x(), p.y());
  return m;
}

// A unit sphere with five bumps of different heights and widths: star-shaped, not convex.
TriMesh bumpySphere() {
  const Eigen::Vector3d bumps[5] = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.3, 1, 0.2).normalized(),
                                    Eigen::Vector3d(0, -0.4, 1).normalized(), Eigen::Vector3d(-1, -1, -1).normalized(),
                                    Eigen::Vector3d(0.5, -1, -0.3).normalized()};
  const double height[5] = {0.6, 0.4, 0.5, 0.3, 0.45}, width[5] = {0.08, 0.05, 0.12, 0.06, 0.04};
  return shapes::starShaped(
      [&](const Eigen::Vector3d& p) {
        const double r = p.norm();
        if (r == 0) return -1.0;
        double radius = 1.0;
        for (int k = 0; k < 5; ++k) radius += height[k] * std::exp(-(1.0 - p.dot(bumps[k]) / r) / width[k]);
        return r - radius;
      },
      2.0, 0.07);
}

void expectTiles(const TriMesh& mesh, const SphericalMap& map) {
  EXPECT_EQ(map.flippedTriangles, 0);
  EXPECT_EQ(map.foldedVertices, 0);
  EXPECT_NEAR(sphereArea(mesh, map.onSphere), 4 * M_PI, 1e-2);
  for (const auto& u : map.onSphere) EXPECT_NEAR(u.norm(), 1.0, 1e-12);
}

// Random points on the mesh, carried to the sphere through the map and back
// by the locator, land where they started.
void expectRoundTrip(const TriMesh& mesh, const SphericalMap& map, const char* name) {
  const SphereLocator locator(mesh, map.onSphere);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, mesh.numTriangles() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double tolerance = 1e-6 * diagonal(mesh);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    SurfacePoint p;
    p.face = face(rng);
    const double s = std::sqrt(unit(rng)), r = unit(rng);
    p.barycentric = Eigen::Vector3d(1 - s, s * (1 - r), s * r);
    const auto& t = mesh.triangles[p.face];
    const Eigen::Vector3d direction = p.barycentric[0] * map.onSphere[t[0]] +
                                      p.barycentric[1] * map.onSphere[t[1]] + p.barycentric[2] * map.onSphere[t[2]];
    const SurfacePoint q = locator.locate(direction);
    ASSERT_GE(q.face, 0);
    EXPECT_NEAR(q.barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(q.barycentric.minCoeff(), -1e-9);
    worst = std::max(worst, (surfacePosition(mesh, q) - surfacePosition(mesh, p)).norm());
  }
  EXPECT_LE(worst, tolerance) << name;
}

}  // namespace

TEST(SphericalMap, IcosphereMapsToItself) {
  const TriMesh sphere = shapes::icosphere(4, 2.0);
  const SphericalMap map = sphericalMap(sphere);
  ASSERT_EQ(map.onSphere.size(), sphere.positions.size());
  double worst = 0;
  for (int v = 0; v < sphere.numVertices(); ++v)
    worst = std::max(worst, (map.onSphere[v] - sphere.positions[v].normalized()).norm());
  EXPECT_LE(worst, 1e-3);
  expectTiles(sphere, map);
}

TEST(SphericalMap, IcosphereIsNearlyAFixedPointOfTheFlow) {
  // Moved off the origin and flowed 20 steps although it is round already.
  TriMesh sphere = shapes::icosphere(4, 0.5);
  const Eigen::Vector3d centre(1, -2, 3);
  for (auto& p : sphere.positions) p += centre;
  SphericalMapOptions options;
  options.roundness = 0;
  options.settled = 0;
  options.maxFlowSteps = 20;
  const SphericalMap map = sphericalMap(sphere, options);
  EXPECT_EQ(map.flowSteps, 20);
  double worst = 0;
  for (int v = 0; v < sphere.numVertices(); ++v)
    worst = std::max(worst, (map.onSphere[v] - (sphere.positions[v] - centre).normalized()).norm());
  EXPECT_LE(worst, 1e-3);
  expectTiles(sphere, map);
}

TEST(SphericalMap, EllipsoidKeepsItsAxes) {
  const TriMesh ellipsoid = shapes::ellipsoid(4, 1.0, 0.6, 0.4);
  const SphericalMap map = sphericalMap(ellipsoid);
  expectTiles(ellipsoid, map);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    EXPECT_GT(map.onSphere[farthestAlong(ellipsoid, e)].dot(e), 0.8) << "axis " << axis;
    EXPECT_GT(map.onSphere[farthestAlong(ellipsoid, -e)].dot(-e), 0.8) << "axis -" << axis;
  }
  expectRoundTrip(ellipsoid, map, "ellipsoid");
}

TEST(SphericalMap, CapsuleKeepsItsLongAxis) {
  const TriMesh capsule = capsuleAlongX();
  const SphericalMap map = sphericalMap(capsule);
  expectTiles(capsule, map);
  EXPECT_GT(map.onSphere[farthestAlong(capsule, Eigen::Vector3d::UnitX())].x(), 0.8);
  EXPECT_LT(map.onSphere[farthestAlong(capsule, -Eigen::Vector3d::UnitX())].x(), -0.8);
  expectRoundTrip(capsule, map, "capsule");
}

TEST(SphericalMap, BumpySphereMapsWithoutFlips) {
  const TriMesh blob = bumpySphere();
  const SphericalMap map = sphericalMap(blob);
  expectTiles(blob, map);
  expectRoundTrip(blob, map, "bumps");
}

TEST(SphericalMap, RepairUntanglesANeedleMesh) {
  // The icosphere stretched 8:1:0.5 has needle triangles with negative cotan
  // weights; the flow does not round it and the projection flips and folds
  // hundreds of triangles. (An isotropic mesh of the same shape maps cleanly.)
  const TriMesh needles = shapes::ellipsoid(3, 8.0, 1.0, 0.5);
  const SphericalMap map = sphericalMap(needles);
  EXPECT_GT(map.flippedBeforeRepair, 0);
  EXPECT_GT(map.repairSweeps, 0);
  expectTiles(needles, map);
  expectRoundTrip(needles, map, "needles");
}

TEST(SphericalMap, ReportsTheFlipsItDidNotRepair) {
  const TriMesh needles = shapes::ellipsoid(3, 8.0, 1.0, 0.5);
  SphericalMapOptions options;
  options.maxRepairSweeps = 0;
  const SphericalMap map = sphericalMap(needles, options);
  EXPECT_GT(map.flippedTriangles, 0);
  EXPECT_EQ(map.flippedTriangles, map.flippedBeforeRepair);
  EXPECT_EQ(map.foldedVertices, map.foldedBeforeRepair);
  EXPECT_EQ(map.repairSweeps, 0);
  // Directions the tangle leaves uncovered still get a triangle, clamped.
  const SphereLocator locator(needles, map.onSphere);
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 200; ++i) {
    const SurfacePoint p = locator.locate(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    ASSERT_GE(p.face, 0);
    EXPECT_NEAR(p.barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(p.barycentric.minCoeff(), 0.0);
  }
}

TEST(SphereLocator, EveryDirectionLandsInATriangleThatContainsIt) {
  const TriMesh ellipsoid = shapes::ellipsoid(5, 1.0, 0.6, 0.4);
  const SphericalMap map = sphericalMap(ellipsoid);
  ASSERT_EQ(map.flippedTriangles, 0);
  const SphereLocator locator(ellipsoid, map.onSphere);
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  const int queries = 10000;
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < queries; ++i) directions.emplace_back(gauss(rng), gauss(rng), gauss(rng));
  // The poles and the phi seam, where the grid's cells meet.
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0),
                                   Eigen::Vector3d(-1, -1e-17, 0.3), Eigen::Vector3d(-1, 1e-17, -0.3)})
    directions.push_back(d);
  std::vector<SurfacePoint> found;
  for (const auto& d : directions) found.push_back(locator.locate(d));
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const SurfacePoint& p = found[i];
    ASSERT_GE(p.face, 0);
    EXPECT_NEAR(p.barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(p.barycentric.minCoeff(), -1e-9);
    // The hit on the flat triangle lies on the query's ray.
    const auto& t = ellipsoid.triangles[p.face];
    const Eigen::Vector3d hit = p.barycentric[0] * map.onSphere[t[0]] + p.barycentric[1] * map.onSphere[t[1]] +
                                p.barycentric[2] * map.onSphere[t[2]];
    EXPECT_LE((hit.normalized() - directions[i].normalized()).norm(), 1e-9) << "query " << i;
  }
  EXPECT_THROW(locator.locate(Eigen::Vector3d::Zero()), InvalidInput);
}

TEST(SphericalMap, RefusesOpenAndHigherGenusMeshes) {
  TriMesh open = shapes::icosphere(3, 1.0);
  open.triangles.pop_back();
  try {
    sphericalMap(open);
    ADD_FAILURE() << "open mesh accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("3 boundary edges (e.g. edge "), std::string::npos) << e.what();
  }
  try {
    sphericalMap(shapes::torus(1.0, 0.3, 24, 12));
    ADD_FAILURE() << "torus accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
  TriMesh insideOut = shapes::icosphere(2, 1.0);
  for (auto& t : insideOut.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(sphericalMap(insideOut), InvalidInput);
  TriMesh twoSpheres = shapes::icosphere(2, 1.0);
  const TriMesh other = shapes::icosphere(2, 1.0);
  const int offset = twoSpheres.numVertices();
  for (const auto& p : other.positions) twoSpheres.positions.push_back(p + Eigen::Vector3d(3, 0, 0));
  for (const auto& t : other.triangles) twoSpheres.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  EXPECT_THROW(sphericalMap(twoSpheres), InvalidInput);
}
