// The mirror plane of a symmetric shape and the centre seams on it, on
// shapes made in code whose plane is known.
#include "Shapes.h"
#include "mesh/MeshTopology.h"
#include "fields/MirrorPlane.h"
#include "mesh/Primitives.h"
#include "seams/CentreSeams.h"
#include "seams/Pieces.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>

using namespace plush;

namespace {

// A capsule along z with a nose in the x = 0 plane (towards +y and up): the
// plane x = 0 is its only mirror plane. Made once (the remeshing takes a second).
const TriMesh& capsuleWithNose() {
  static const TriMesh mesh = shapes::starShaped(
      [](const Eigen::Vector3d& p) {
        return std::min(capsuleDistance(p, {0, 0, -0.6}, {0, 0, 0.6}, 0.5),
                        capsuleDistance(p, {0, 0, 0}, {0, 0.75, 0.4}, 0.25));
      },
      1.5, 0.06);
  return mesh;
}

}  // namespace

TEST(MirrorPlane, FindsTheOnePlaneOfAShapeTurnedAndMoved) {
  TriMesh mesh = capsuleWithNose();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(3, -2, 1);
  for (auto& p : mesh.positions) p = turn * p + shift;
  const auto plane = findMirrorPlane(mesh);
  ASSERT_TRUE(plane.has_value());
  EXPECT_GT(std::abs(plane->normal.dot(turn * Eigen::Vector3d::UnitX())), 0.999);
  // The shape's origin, moved along, lies on the plane.
  EXPECT_LT(std::abs(plane->signedDistance(shift)), 0.01);
  EXPECT_LT(plane->meanError, 0.01);
}

TEST(MirrorPlane, AShapeWithArmsEveryWhichWayMatchesItsBestPlaneFarWorse) {
  const TriMesh arms = shapes::starShaped(
      [](const Eigen::Vector3d& p) {
        double d = capsuleDistance(p, {0, 0, 0}, {0.9, 0.3, 0.1}, 0.3);
        d = std::min(d, capsuleDistance(p, {0, 0, 0}, {-0.2, 0.9, -0.5}, 0.2));
        d = std::min(d, capsuleDistance(p, {0, 0, 0}, {0.1, -0.4, 0.9}, 0.35));
        return std::min(d, capsuleDistance(p, {0, 0, 0}, {-0.7, -0.5, -0.3}, 0.25));
      },
      1.5, 0.06);
  const auto symmetric = findMirrorPlane(capsuleWithNose());
  const auto best = findMirrorPlane(arms, 1.0);
  ASSERT_TRUE(symmetric.has_value());
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(best->meanError, 5.0 * symmetric->meanError);
  // Under a bound between the two, only the symmetric shape has a plane.
  const double bound = std::sqrt(best->meanError * symmetric->meanError);
  EXPECT_TRUE(findMirrorPlane(capsuleWithNose(), bound).has_value());
  EXPECT_FALSE(findMirrorPlane(arms, bound).has_value());
}

TEST(MirrorPlane, RoundShapesHaveThreePlanes) {
  EXPECT_EQ(findMirrorPlanes(shapes::capsule(0.6, 0.5, 0.08)).size(), 3u);
  EXPECT_EQ(findMirrorPlanes(shapes::ellipsoid(3, 1.0, 0.7, 0.5)).size(), 3u);
  EXPECT_EQ(findMirrorPlanes(shapes::icosphere(3)).size(), 3u);
}

TEST(CentreSeams, ByDefaultOnlyAShapeWithOneMirrorPlaneGetsThem) {
  int planes = -1;
  const auto nose = centreSeamPlane(capsuleWithNose(), CentreSeamMode::Bilateral, &planes);
  ASSERT_TRUE(nose.has_value());
  EXPECT_EQ(planes, 1);
  EXPECT_GT(std::abs(nose->normal.x()), 0.999);
  const TriMesh capsule = shapes::capsule(0.6, 0.5, 0.08);
  EXPECT_FALSE(centreSeamPlane(capsule, CentreSeamMode::Bilateral, &planes).has_value());
  EXPECT_EQ(planes, 3);
  EXPECT_TRUE(centreSeamPlane(capsule, CentreSeamMode::AnyPlane).has_value());
  EXPECT_FALSE(centreSeamPlane(capsuleWithNose(), CentreSeamMode::Off, &planes).has_value());
  EXPECT_EQ(planes, 0);
  CentreSeamMode mode = CentreSeamMode::Off;
  EXPECT_TRUE(valueOf(kCentreSeamModes, "on", mode));
  EXPECT_EQ(mode, CentreSeamMode::AnyPlane);
  EXPECT_FALSE(valueOf(kCentreSeamModes, "yes", mode));
  EXPECT_EQ(mode, CentreSeamMode::AnyPlane);
  EXPECT_STREQ(nameOf(kCentreSeamModes, CentreSeamMode::Bilateral), "bilateral");
}

TEST(CentreSeams, ALoopOnThePlaneCutsTheShapeIntoEqualHalves) {
  const TriMesh& mesh = capsuleWithNose();
  const MeshTopology topo = buildTopology(mesh);
  const auto plane = findMirrorPlane(mesh);
  ASSERT_TRUE(plane.has_value());
  const std::vector<int> centre = centreSeamEdges(mesh, topo, edgeLengths(mesh, topo), *plane);
  ASSERT_FALSE(centre.empty());
  // A simple closed loop: every vertex on it has two of its edges.
  std::map<int, int> degree;
  for (int e : centre)
    for (int v : topo.edges[e]) ++degree[v];
  for (const auto& [v, d] : degree) EXPECT_EQ(d, 2) << "vertex " << v;
  // On the plane, within two mean edge lengths.
  const double edge = meanEdgeLength(mesh);
  for (int e : centre)
    for (int v : topo.edges[e]) EXPECT_LT(std::abs(plane->signedDistance(mesh.positions[v])), 2.0 * edge);
  // Two halves of the same area.
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  for (int e : centre) kinds[e] = 1;
  const PieceSet pieces = findPieces(topo, mesh.numTriangles(), kinds);
  ASSERT_EQ(pieces.count(), 2);
  double area[2] = {0, 0};
  for (int p = 0; p < 2; ++p)
    for (int f : pieces.faces[p]) area[p] += triangleArea(mesh, f);
  EXPECT_NEAR(area[0] / area[1], 1.0, 0.03);
}
