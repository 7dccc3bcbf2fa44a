// Skeleton on shapes with a known axis structure.
#include "Shapes.h"
#include "fields/Skeleton.h"
#include "fields/CurveSkeleton.h"
#include "fields/SkeletonBones.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>

using namespace plush;

namespace {
const Bone& longestBone(const BoneSet& set) {
  const Bone* best = &set.bones.front();
  for (const auto& b : set.bones)
    if ((b.end - b.start).norm() > (best->end - best->start).norm()) best = &b;
  return *best;
}
}  // namespace

TEST(Skeleton, CapsuleMainBoneIsParallelToTheAxis) {
  const TriMesh capsule = shapes::capsule(1.5, 0.4, 0.05);
  const SkeletonField s = computeSkeleton(capsule);
  const Bone& main = longestBone(s.bones);
  EXPECT_GT(std::abs(main.direction.dot(Eigen::Vector3d::UnitZ())), 0.99);
  EXPECT_GT((main.end - main.start).norm(), 1.5);  // most of the 3.8 length
}

TEST(Skeleton, WeightsSumToOneAndAreSorted) {
  const TriMesh capsule = shapes::capsule(1.0, 0.4, 0.06);
  const SkeletonField s = computeSkeleton(capsule);
  for (int v = 0; v < capsule.numVertices(); ++v) {
    const auto& w = s.weights.weight[v];
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
    for (int k = 1; k < kBonesPerVertex; ++k) EXPECT_LE(w[k], w[k - 1]);
    EXPECT_GE(s.weights.bone[v][0], 0);
  }
}

TEST(Skeleton, StarOfSixCapsulesHasSixLeaves) {
  const TriMesh star = shapes::capsuleStar(1.0, 0.22, 0.04);
  const SkeletonField s = computeSkeleton(star);
  ASSERT_EQ(s.bones.leaves.size(), 6u);
  // One leaf per arm, near its tip.
  int arms = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d tip = Eigen::Vector3d::Zero();
      tip[axis] = sign * 1.22;
      for (int leaf : s.bones.leaves)
        if ((s.curve.nodes[leaf] - tip).norm() < 0.5) { ++arms; break; }
    }
  EXPECT_EQ(arms, 6);
}

// A mesh over the flow's vertex budget is coarsened before the flow: the
// same six arms come out, each vertex on a node of its own arm.
TEST(CurveSkeleton, ACoarsenedFlowFindsTheSameArms) {
  const TriMesh star = shapes::capsuleStar(0.8, 0.25, 0.07);
  const int budget = star.numVertices() / 3;
  const CurveSkeleton full = computeCurveSkeleton(star, star.numVertices());
  const CurveSkeleton coarse = computeCurveSkeleton(star, budget);
  const BoneSet fullBones = splitIntoBones(full, 0.01), coarseBones = splitIntoBones(coarse, 0.01);
  ASSERT_EQ(fullBones.leaves.size(), 6u);
  ASSERT_EQ(coarseBones.leaves.size(), 6u);
  for (int leaf : coarseBones.leaves) {
    double nearest = INFINITY;
    for (int other : fullBones.leaves) nearest = std::min(nearest, (coarse.nodes[leaf] - full.nodes[other]).norm());
    EXPECT_LT(nearest, 0.1) << "leaf at " << coarse.nodes[leaf].transpose();
  }
  // Each vertex's node lies on the axis of the arm the vertex is on (the
  // largest coordinate picks the arm; the middle ball is left out).
  int checked = 0;
  for (int v = 0; v < star.numVertices(); ++v) {
    ASSERT_GE(coarse.vertexNode[v], 0);
    const Eigen::Vector3d& p = star.positions[v];
    int axis = 0;
    p.cwiseAbs().maxCoeff(&axis);
    if (std::abs(p[axis]) < 0.5) continue;
    const Eigen::Vector3d& node = coarse.nodes[coarse.vertexNode[v]];
    EXPECT_GT(node[axis] * p[axis], 0.0) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, star.numVertices() / 3);
}

TEST(SkeletonBones, BentChainIsSplitAtTheBend) {
  // An L-shaped chain of 21 nodes: 10 steps along x, then 10 along y.
  CurveSkeleton c;
  for (int i = 0; i <= 10; ++i) c.nodes.emplace_back(i * 0.1, 0, 0);
  for (int i = 1; i <= 10; ++i) c.nodes.emplace_back(1.0, i * 0.1, 0);
  for (int i = 0; i < 20; ++i) c.edges.push_back({i, i + 1});
  const BoneSet set = splitIntoBones(c, 0.01);
  ASSERT_EQ(set.bones.size(), 2u);
  EXPECT_EQ(set.leaves.size(), 2u);
  EXPECT_NEAR(std::abs(set.bones[0].direction.x()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(set.bones[1].direction.y()), 1.0, 1e-12);
}

TEST(SkeletonBones, JunctionSplitsChains) {
  // A T: three arms from node 0.
  CurveSkeleton c;
  c.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {-2, 0, 0}, {0, 1, 0}, {0, 2, 0}};
  c.edges = {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}};
  const BoneSet set = splitIntoBones(c, 0.01);
  EXPECT_EQ(set.bones.size(), 3u);
  EXPECT_EQ(set.leaves.size(), 3u);
}

// CGAL's flow keeps its elements in sets ordered by address; the skeleton
// must still be a function of the mesh alone, whatever the heap looks like.
TEST(CurveSkeleton, DoesNotDependOnTheHeapLayout) {
  const TriMesh star = shapes::capsuleStar(0.8, 0.25, 0.05);
  const CurveSkeleton first = computeCurveSkeleton(star);
  // Scatter the free lists: keep every other block of odd sizes alive.
  std::vector<std::unique_ptr<char[]>> kept;
  for (int i = 0; i < 20000; ++i) {
    auto block = std::make_unique<char[]>(24 + (i * 37) % 200);
    if (i % 2) kept.push_back(std::move(block));
  }
  const CurveSkeleton second = computeCurveSkeleton(star);
  // And through the coarsening (its collapse keeps edges in sets by address too).
  const CurveSkeleton coarseFirst = computeCurveSkeleton(star, star.numVertices() / 2);
  kept.clear();
  for (int i = 0; i < 20000; ++i) {
    auto block = std::make_unique<char[]>(40 + (i * 53) % 300);
    if (i % 3) kept.push_back(std::move(block));
  }
  const CurveSkeleton coarseSecond = computeCurveSkeleton(star, star.numVertices() / 2);
  EXPECT_EQ(coarseFirst.vertexNode, coarseSecond.vertexNode);
  ASSERT_EQ(coarseFirst.nodes.size(), coarseSecond.nodes.size());
  for (std::size_t k = 0; k < coarseFirst.nodes.size(); ++k) EXPECT_EQ(coarseFirst.nodes[k], coarseSecond.nodes[k]);
  ASSERT_EQ(first.nodes.size(), second.nodes.size());
  for (std::size_t k = 0; k < first.nodes.size(); ++k) EXPECT_EQ(first.nodes[k], second.nodes[k]) << "node " << k;
  EXPECT_EQ(first.edges, second.edges);
  EXPECT_EQ(first.vertexNode, second.vertexNode);
}
