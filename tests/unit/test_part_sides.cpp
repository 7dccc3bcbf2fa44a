// Part sides (parts/PartSides) on shapes with known sides: a flat disc gets a
// front and a back that meet at its rim, a round body across a mirror plane
// a front and a back about its silhouette seen in the plane, and a generated
// toy's parts the shapes its generator gave them.
#include "Shapes.h"
#include "mesh/MeshReader.h"
#include "mesh/Prepare.h"
#include "parts/MakeToy.h"
#include "parts/RefineSegmentation.h"
#include "seams/Pieces.h"
#include "seams/SegmentationParts.h"
#include "parts/PartSides.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

using namespace plush;

namespace {

Eigen::Vector3d faceNormal(const TriMesh& mesh, int f) {
  const auto& t = mesh.triangles[f];
  return (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).normalized();
}

// The area of each side label.
std::map<int, double> sideAreas(const TriMesh& mesh, const std::vector<int>& faceSide) {
  std::map<int, double> area;
  for (int f = 0; f < mesh.numTriangles(); ++f) area[faceSide[f]] += triangleArea(mesh, f);
  return area;
}

// The share of the area of faces facing `direction` by more than `cosine`
// (either way) that lies on the side they face.
double facingAgreement(const TriMesh& mesh, const std::vector<int>& faceSide, const Eigen::Vector3d& direction,
                       double cosine) {
  double agree = 0, all = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double c = faceNormal(mesh, f).dot(direction);
    if (std::abs(c) < cosine) continue;
    const double a = triangleArea(mesh, f);
    all += a;
    if ((c > 0) == (faceSide[f] == 0)) agree += a;
  }
  return all > 0 ? agree / all : 0.0;
}

}  // namespace

TEST(PartSides, AFlatDiscGetsAFrontAndABackThatMeetAtItsRim) {
  const TriMesh disc = shapes::ellipsoid(4, 1.0, 1.0, 0.25);
  const MeshTopology topo = buildTopology(disc);
  const PartSidesResult sides = splitPartSides(disc, topo, std::vector<int>(disc.numTriangles(), 0), nullptr);
  ASSERT_EQ(sides.parts.size(), 1u);
  EXPECT_EQ(sides.parts[0].shape, PartShape::Flat);
  EXPECT_GT(std::abs(sides.parts[0].facing.z()), 0.999);
  const std::map<int, double> area = sideAreas(disc, sides.faceSide);
  ASSERT_EQ(area.size(), 2u);
  EXPECT_NEAR(area.begin()->second / surfaceArea(disc), 0.5, 0.03);
  // Away from the rim, every face is on the side it faces.
  EXPECT_NEAR(facingAgreement(disc, sides.faceSide, sides.parts[0].facing, 0.3), 1.0, 1e-9);
}

TEST(PartSides, ARoundBodyAcrossAMirrorPlaneIsCutAboutItsSilhouetteSeenInThePlane) {
  // Widest along y, deepest along x (the plane's normal), shallowest along
  // z: seen from the front (z) its silhouette is the side seam.
  const TriMesh body = shapes::ellipsoid(4, 0.9, 1.4, 0.6);
  const MeshTopology topo = buildTopology(body);
  MirrorPlane plane;  // x = 0
  const PartSidesResult sides = splitPartSides(body, topo, std::vector<int>(body.numTriangles(), 0), &plane);
  ASSERT_EQ(sides.parts.size(), 1u);
  EXPECT_NE(sides.parts[0].shape, PartShape::Limb);
  EXPECT_LT(std::abs(sides.parts[0].facing.x()), 1e-9);  // in the plane: the sides mirror themselves
  EXPECT_GT(std::abs(sides.parts[0].facing.z()), 0.999);
  const std::map<int, double> area = sideAreas(body, sides.faceSide);
  ASSERT_EQ(area.size(), 2u);
  EXPECT_NEAR(area.begin()->second / surfaceArea(body), 0.5, 0.03);
  EXPECT_NEAR(facingAgreement(body, sides.faceSide, sides.parts[0].facing, 0.3), 1.0, 1e-9);
  // Without the plane it is seen along the direction it faces most, z too.
  const PartSidesResult free = splitPartSides(body, topo, std::vector<int>(body.numTriangles(), 0), nullptr);
  EXPECT_GT(std::abs(free.parts[0].facing.z()), 0.999);
}

TEST(PartSides, ANarrowSideIsNotCut) {
  // A thin rod, as one part: each side would be a strip a few percent of
  // its length wide.
  const TriMesh rod = shapes::ellipsoid(4, 0.04, 0.04, 1.0);
  const MeshTopology topo = buildTopology(rod);
  const PartSidesResult sides = splitPartSides(rod, topo, std::vector<int>(rod.numTriangles(), 0), nullptr);
  EXPECT_TRUE(sides.parts[0].facing.isZero());
  EXPECT_EQ(sides.faceSide, std::vector<int>(rod.numTriangles(), 0));
  // With no least width it is.
  PartSidesOptions any;
  any.minSideShare = 0.0;
  const PartSidesResult cut = splitPartSides(rod, topo, std::vector<int>(rod.numTriangles(), 0), nullptr, any);
  EXPECT_EQ(sideAreas(rod, cut.faceSide).size(), 2u);
}

TEST(PartSides, AToysEarsAreFlatItsLimbsPointAwayAndItsBodyIsCutInThePlane) {
  const Toy toy = makeToy(3);
  const MeshTopology topo = buildTopology(toy.united);
  MirrorPlane plane;  // the generator's toys are symmetric about x = 0 (up +y, face +z)
  const PartSidesResult sides = splitPartSides(toy.united, topo, toy.facePart, &plane);
  ASSERT_EQ(sides.parts.size(), toy.model.parts.size());
  int ears = 0, limbs = 0;
  for (std::size_t p = 0; p < toy.model.parts.size(); ++p) {
    const ToyPart& part = toy.model.parts[p];
    const PartSide& side = sides.parts[p];
    SCOPED_TRACE(part.name);
    switch (part.category) {
      case PartCategory::Body:
        EXPECT_FALSE(side.facing.isZero());
        EXPECT_LT(std::abs(side.facing.x()), 1e-9);
        break;
      case PartCategory::Ear:
        EXPECT_EQ(side.shape, PartShape::Flat);
        ++ears;
        break;
      case PartCategory::Arm:
      case PartCategory::Leg: {
        EXPECT_EQ(side.shape, PartShape::Limb);
        // From where it joins the body towards its end.
        const Eigen::Vector3d out = (part.end - part.center).normalized();
        EXPECT_GT(side.axis.dot(out), 0.7);
        ++limbs;
        break;
      }
      default: break;
    }
  }
  EXPECT_GE(ears, 2);
  EXPECT_GE(limbs, 4);
  // Deterministic.
  EXPECT_EQ(splitPartSides(toy.united, topo, toy.facePart, &plane).faceSide, sides.faceSide);
}

namespace {

// The number of connected patches of faces with each label.
std::map<int, int> patchesPerLabel(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& label) {
  std::vector<std::uint8_t> between(topo.numEdges(), 0);
  for (int e = 0; e < topo.numEdges(); ++e)
    for (int f : topo.edgeFaces[e])
      if (label[f] != label[topo.edgeFaces[e].front()]) between[e] = 1;
  std::map<int, int> patches;
  for (const std::vector<int>& piece : findPieces(topo, mesh.numTriangles(), between).faces) ++patches[label[piece.front()]];
  return patches;
}

}  // namespace

TEST(PartSides, EachSideOfTheFemursPartsIsOnePatch) {
  // Along a bone's shaft its faces face neither way much; the minimum cut
  // left islands of one side inside the other there, each a piece of its
  // own (the femur's pattern had 91 pieces too narrow to sew, 15 now).
  const std::string path = std::string(PLUSH_SAMPLES_DIR) + "/femur.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "samples missing";
  const TriMesh mesh = prepareMesh(readMesh(path), "femur").mesh;
  const MeshTopology topo = buildTopology(mesh);
  const std::vector<int> parts = refineParts(mesh, topo, segmentParts(mesh).facePart);
  const std::map<int, int> before = patchesPerLabel(mesh, topo, parts);
  const PartSidesResult sides = splitPartSides(mesh, topo, parts, nullptr);
  int cut = 0;
  for (const PartSide& side : sides.parts) cut += !side.facing.isZero();
  EXPECT_GT(cut, 0);
  // At most two patches a side (where a part's pad leaves the rest in two
  // pieces, a side can be whole in only one of them); islands gave 58.
  for (const auto& [label, count] : patchesPerLabel(mesh, topo, sides.faceSide))
    EXPECT_LE(count, std::max(2, before.count(label) ? before.at(label) : 1)) << "side " << label;
}
