// Editing a toy by parts: a part moved, turned or scaled and merged back
// gives one closed, manifold surface with the part where it was sent.
#include "mesh/MeshCheck.h"
#include "mesh/MeshRepair.h"
#include "mesh/Errors.h"
#include "parts/EditPart.h"
#include "parts/MakeToy.h"

#include <gtest/gtest.h>

#include <map>

using namespace plush;

namespace {

// Area and area centroid of the faces labelled `label`.
std::pair<double, Eigen::Vector3d> labelArea(const TriMesh& mesh, int label) {
  double area = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (mesh.faceLabel[f] == label) area += triangleArea(mesh, f), centroid += triangleArea(mesh, f) * triangleCentroid(mesh, f);
  return {area, area > 0 ? Eigen::Vector3d(centroid / area) : centroid};
}

void expectWatertight(const TriMesh& mesh, const std::string& what) {
  const MeshCheckReport check = checkMesh(mesh, what);
  EXPECT_FALSE(check.hasFatal()) << check.text();
  EXPECT_EQ(check.boundaryEdges, 0) << what;
  EXPECT_EQ(check.components, 1) << what;
  EXPECT_EQ(findSelfIntersections(mesh).pairs, 0) << what;
}

// Toy 3 as a component-based model: its face labels are its parts.
struct LabelledToy {
  Toy toy = makeToy(3);
  TriMesh mesh;
  LabelledToy() {
    mesh = toy.united;
    mesh.faceLabel = toy.facePart;
  }
  int part(const std::string& name) const {
    for (std::size_t i = 0; i < toy.model.parts.size(); ++i)
      if (toy.model.parts[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "toy 3 has no " << name;
    return -1;
  }
};

}  // namespace

TEST(EditPart, FaceLabelsAreTheParts) {
  const LabelledToy t;
  const ModelParts parts = modelParts(t.mesh);
  EXPECT_EQ(parts.source, "face labels");
  EXPECT_EQ(parts.parts, static_cast<int>(t.toy.model.parts.size()));
  EXPECT_EQ(parts.facePart, t.toy.facePart);  // labels 0..n-1 keep their numbers
  const int head = t.part("head");
  EXPECT_EQ(partNear(t.mesh, parts.facePart, t.toy.model.parts[head].center + Eigen::Vector3d(0, 0, 10)), head)
      << "the point above the toy is nearest the head";
}

TEST(EditPart, AnArmMovedAndTurnedIsMergedBackWhereItWasSent) {
  const LabelledToy t;
  const int arm = t.part("arm_left");
  const auto [area0, centroid0] = labelArea(t.mesh, arm);
  PartPlacement placement;
  placement.translation = Eigen::Vector3d(0, 0, -0.08);  // down the side, about a tenth of the arm
  placement.rotationDegrees = Eigen::Vector3d(0, 10, 0);
  const EditedModel edited = editPart(t.mesh, t.toy.facePart, arm, placement);
  expectWatertight(edited.mesh, "toy 3, arm moved");
  EXPECT_EQ(edited.partLabel, arm);
  EXPECT_GE(edited.restHoles, 1);
  // The arm keeps its surface (some of it buried in the body, some freed)
  // and its visible centroid follows the move; the other parts keep theirs.
  const auto [area1, centroid1] = labelArea(edited.mesh, arm);
  EXPECT_NEAR(area1, area0, 0.15 * area0);
  EXPECT_LT(centroid1.z() - centroid0.z(), -0.04);
  for (int p = 0; p < static_cast<int>(t.toy.model.parts.size()); ++p) {
    if (p == arm) continue;
    EXPECT_GT(labelArea(edited.mesh, p).first, 0.7 * labelArea(t.mesh, p).first) << t.toy.model.parts[p].name;
  }
}

TEST(EditPart, AHeadScaledUpGrowsByTheSquareOfTheScale) {
  const LabelledToy t;
  const int head = t.part("head");
  PartPlacement placement;
  placement.scale = 1.2;
  const EditedModel edited = editPart(t.mesh, t.toy.facePart, head, placement);
  expectWatertight(edited.mesh, "toy 3, head scaled");
  const double ratio = labelArea(edited.mesh, head).first / labelArea(t.mesh, head).first;
  EXPECT_GT(ratio, 1.3);  // 1.44 on the free surface, less where the bigger head sinks into the body and ears
  EXPECT_LT(ratio, 1.5);
}

TEST(EditPart, BadEditsAreRefusedWithTheReason) {
  const LabelledToy t;
  const int arm = t.part("arm_left");
  PartPlacement away;
  away.translation = Eigen::Vector3d(10, 0, 0);
  try {
    editPart(t.mesh, t.toy.facePart, arm, away);
    FAIL() << "an arm moved off the toy was merged";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("does not touch the rest"), std::string::npos) << e.what();
  }
  EXPECT_THROW(editPart(t.mesh, t.toy.facePart, 99, away), InvalidInput);
  EXPECT_THROW(editPart(t.mesh, t.toy.facePart, arm, {}), InvalidInput);  // not moved
  PartPlacement flat;
  flat.scale = 0;
  EXPECT_THROW(editPart(t.mesh, t.toy.facePart, arm, flat), InvalidInput);
}
