// The sample meshes of the paper: every limb, ear, horn and tail (skeleton
// leaf) has a protrusion extreme point near it.
#include "fields/ConformalFactor.h"
#include "fields/ExtremePoints.h"
#include "fields/Skeleton.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"
#include "mesh/Prepare.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace plush;

class SampleMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(SampleMesh, EverySkeletonLeafHasAnExtremePointNearby) {
  const std::string path = std::string(PLUSH_SAMPLES_DIR) + "/" + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing: run ./run.sh samples";
  const PreparedMesh prepared = prepareMesh(readMesh(path), GetParam());
  const TriMesh& mesh = prepared.mesh;  // unit bounding-box diagonal
  const auto extremes = findExtremePoints(buildTopology(mesh), computeConformalFactor(mesh));
  const SkeletonField skeleton = computeSkeleton(mesh);
  ASSERT_GE(skeleton.bones.leaves.size(), 4u);
  for (int leaf : skeleton.bones.leaves) {
    double nearest = INFINITY;
    for (const auto& e : extremes)
      if (e.protrusion) nearest = std::min(nearest, (mesh.positions[e.vertex] - skeleton.curve.nodes[leaf]).norm());
    EXPECT_LE(nearest, 0.05) << GetParam() << ": leaf at " << skeleton.curve.nodes[leaf].transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, SampleMesh, ::testing::Values("triceratops.off", "bear.off"));
