// Edge weights: Ws prefers edges along the skeleton, Wc prefers curved places.
#include "Shapes.h"
#include "fields/AxisAverage.h"
#include "fields/Curvature.h"
#include "fields/EdgeWeights.h"
#include "fields/Skeleton.h"

#include <gtest/gtest.h>

using namespace plush;

TEST(EdgeWeights, CapsuleSeamsRunAlongTheAxis) {
  const TriMesh capsule = shapes::capsule(1.5, 0.4, 0.05);
  const MeshTopology topo = buildTopology(capsule);
  const SkeletonField s = computeSkeleton(capsule);
  std::vector<Eigen::Vector3d> axes;
  for (const auto& b : s.bones.bones) axes.push_back(b.direction);
  const EdgeWeightField w = computeEdgeWeights(capsule, topo, computeCurvature(capsule).mean, axes, s.weights);

  double along = 0, around = 0;
  int nAlong = 0, nAround = 0;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const Eigen::Vector3d a = capsule.positions[topo.edges[e][0]], b = capsule.positions[topo.edges[e][1]];
    if (std::abs(a.z()) > 1.0 || std::abs(b.z()) > 1.0) continue;  // the cylindrical middle only
    const double c = std::abs((b - a).normalized().z());
    if (c > 0.9) { along += w.ws[e]; ++nAlong; }
    if (c < 0.1) { around += w.ws[e]; ++nAround; }
  }
  ASSERT_GT(nAlong, 10);
  ASSERT_GT(nAround, 10);
  EXPECT_LT(along / nAlong, 0.3);
  EXPECT_GT(around / nAround, 0.9);
  for (int e = 0; e < topo.numEdges(); ++e) {
    ASSERT_GE(w.w[e], 0.0);
    ASSERT_LE(w.w[e], 1.0);
  }
}

TEST(EdgeWeights, FormulaAndExponents) {
  // A single triangle, one bone along x with weight 1 everywhere.
  TriMesh t;
  t.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  t.triangles = {{0, 1, 2}};
  const MeshTopology topo = buildTopology(t);
  VertexBoneWeights bw;
  bw.bone.assign(3, {0, -1, -1, -1});
  bw.weight.assign(3, {1, 0, 0, 0});
  const Eigen::VectorXd h = Eigen::Vector3d(1.0, 0.0, 0.5);
  const EdgeWeightField w = computeEdgeWeights(t, topo, h, {Eigen::Vector3d::UnitX()}, bw, {0.3, 0.3, 0.8});
  for (int e = 0; e < topo.numEdges(); ++e) {
    const int a = topo.edges[e][0], b = topo.edges[e][1];
    const Eigen::Vector3d d = t.positions[b] - t.positions[a];
    EXPECT_NEAR(w.wg[e], d.norm() / std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(w.ws[e], 1.0 - std::abs(d.normalized().x()), 1e-12);
    EXPECT_NEAR(w.wc[e], 1.0 / (1.0 + std::abs(h[a]) + std::abs(h[b])), 1e-12);
    EXPECT_NEAR(w.w[e], std::pow(w.wg[e], 0.3) * std::pow(w.ws[e], 0.3) * std::pow(w.wc[e], 0.8), 1e-12);
  }
}

TEST(AxisAverage, OppositeDirectionsDoNotCancel) {
  const Eigen::Vector3d dirs[2] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX()};
  const double w[2] = {0.5, 0.5};
  const AxisAverage avg = averageAxis(dirs, w, 2);
  EXPECT_NEAR(std::abs(avg.axis.x()), 1.0, 1e-12);
  EXPECT_NEAR(avg.agreement, 1.0, 1e-12);
}

TEST(AxisAverage, PerpendicularBonesAgreeLess) {
  const Eigen::Vector3d dirs[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double w[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  EXPECT_LT(averageAxis(dirs, w, 3).agreement, 0.5);
}
