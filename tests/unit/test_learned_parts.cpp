// The learned part segmenter: the training data lie on the toys' surfaces
// with their parts' categories, the training loop learns (a tiny network's
// loss falls on a fixed batch), weights survive saving, and the shipped
// weights segment held-out toys (seeds below the training set's) as well as
// docs/segmenter.md states, whichever axis the toy stands on.
#include "learn/MeshPoints.h"
#include "learn/PointNetSegmenter.h"
#include "learn/SegmenterTraining.h"
#include "mesh/Errors.h"
#include "mesh/Primitives.h"
#include "parts/LearnedParts.h"
#include "parts/MakeToy.h"
#include "parts/RefineSegmentation.h"
#include "parts/ToyPoints.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

using namespace plush;
namespace fs = std::filesystem;

namespace {

PointNetSize tinyNetwork() {
  PointNetSize s;
  s.centroids1 = 32, s.neighbours1 = 8, s.radius1 = 0.3, s.mlp1 = {16, 16};
  s.centroids2 = 8, s.neighbours2 = 8, s.radius2 = 0.6, s.mlp2 = {16, 32};
  s.mlp3 = {32}, s.fp3 = {32}, s.fp2 = {16}, s.fp1 = {16}, s.head = 16;
  return s;
}

std::vector<int> categoriesOf(const Toy& toy, const std::vector<int>& facePart) {
  std::vector<int> out(facePart.size());
  for (std::size_t f = 0; f < facePart.size(); ++f) out[f] = static_cast<int>(toy.model.parts[facePart[f]].category);
  return out;
}

double areaShare(const TriMesh& mesh, const std::vector<int>& a, const std::vector<int>& b) {
  double same = 0.0, total = 0.0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    total += triangleArea(mesh, f);
    if (a[f] == b[f]) same += triangleArea(mesh, f);
  }
  return same / total;
}

}  // namespace

TEST(ToyPoints, PointsLieOnTheToyWithTheirPartsCategories) {
  const ToyModel toy = makeToyModel(4);
  ToyPointOptions options;
  options.points = 2000;
  options.augment = false;
  options.normalize = false;
  options.seed = 7;
  const PointCloud cloud = toyPoints(toy, options);
  ASSERT_EQ(cloud.size(), 2000);
  ASSERT_EQ(cloud.category.size(), 2000u);
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
    EXPECT_NEAR(blendedDistance(toy, p, 0.0), 0.0, 1e-5);  // on the union's surface
    // On a part of its category: the part it lies on.
    double nearest = 1e9;
    int category = -1;
    for (const ToyPart& part : toy.parts)
      if (std::abs(partSignedDistance(part, p)) < nearest)
        nearest = std::abs(partSignedDistance(part, p)), category = static_cast<int>(part.category);
    EXPECT_EQ(cloud.category[i], category);
  }
  std::set<int> categories(cloud.category.begin(), cloud.category.end());
  std::set<int> expected;
  for (const ToyPart& part : toy.parts) expected.insert(static_cast<int>(part.category));
  EXPECT_EQ(categories, expected);  // every part shows, no category is made up
  for (int i = 0; i < cloud.size(); ++i)
    EXPECT_NEAR(Eigen::Vector3d(cloud.normals[3 * i], cloud.normals[3 * i + 1], cloud.normals[3 * i + 2]).norm(), 1.0, 1e-5);
  // The same options draw the same cloud; normalised, the farthest point is at 1.
  EXPECT_EQ(toyPoints(toy, options).xyz, cloud.xyz);
  options.normalize = true;
  options.augment = true;
  const PointCloud normalised = toyPoints(toy, options);
  double farthest = 0.0;
  for (int i = 0; i < normalised.size(); ++i)
    farthest = std::max<double>(farthest, Eigen::Vector3d(normalised.xyz[3 * i], normalised.xyz[3 * i + 1], normalised.xyz[3 * i + 2]).norm());
  EXPECT_NEAR(farthest, 1.0, 0.01);  // the jitter after the scaling
}

TEST(ToyPoints, SmoothJunctionsLieOnTheBlendedSurfaceOutsideTheUnion) {
  const Toy toy = makeToy(5);
  const double blend = 0.06;
  const TriMesh smooth = blendJunctions(toy.united, toy.model, blend);
  double largestMove = 0.0, worst = 0.0;
  for (int v = 0; v < smooth.numVertices(); ++v) {
    worst = std::max(worst, std::abs(blendedDistance(toy.model, smooth.positions[v], blend)));
    largestMove = std::max(largestMove, (smooth.positions[v] - toy.united.positions[v]).norm());
    // Outside (or on) every part: the fillets fill the creases in.
    EXPECT_GE(blendedDistance(toy.model, smooth.positions[v], 0.0), -1e-6);
  }
  EXPECT_LT(worst, 1e-5);
  // Where parts meet the surface moves out (most in the creases' deepest corners), never by much more than blend.
  EXPECT_GT(largestMove, 0.3 * blend);
  EXPECT_LT(largestMove, 3.0 * blend);
}

TEST(MeshPoints, PointsOnASphereAreSpreadByAreaAndScaledIntoTheUnitBall) {
  const TriMesh sphere = icosphere(4, 3.0);
  std::vector<int> face;
  PointCloud cloud = surfacePoints(sphere, 4000, 11, &face);
  ASSERT_EQ(cloud.size(), 4000);
  ASSERT_EQ(face.size(), 4000u);
  int upper = 0;
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
    const Eigen::Vector3d n(cloud.normals[3 * i], cloud.normals[3 * i + 1], cloud.normals[3 * i + 2]);
    EXPECT_NEAR(p.norm(), 3.0, 0.02);
    EXPECT_GT(n.dot(p.normalized()), 0.99);  // outward
    upper += p.y() > 0;
  }
  EXPECT_NEAR(upper / 4000.0, 0.5, 0.03);
  normalizeCloud(cloud);
  double farthest = 0.0;
  for (int i = 0; i < cloud.size(); ++i)
    farthest = std::max<double>(farthest, Eigen::Vector3d(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]).norm());
  EXPECT_NEAR(farthest, 1.0, 1e-6);
}

TEST(SegmenterTraining, ATinyNetworkLearnsAFixedBatch) {
  PointNetSegmenter net(tinyNetwork(), 3);
  std::vector<PointCloud> batch;
  for (unsigned seed : {21u, 22u}) {
    ToyPointOptions options;
    options.points = 256;
    options.seed = seed;
    batch.push_back(toyPoints(makeToyModel(seed), options));
  }
  const double before = segmenterLoss(net, batch);
  SegmenterTrainingOptions training;
  training.steps = 60;
  training.batch = 2;
  training.learningRate = 5e-3;
  training.halvingSteps = 1000;
  const std::vector<TrainingStep> log =
      trainSegmenter(net, [&](int, int item) { return batch[static_cast<std::size_t>(item)]; }, training);
  ASSERT_EQ(log.size(), 60u);
  const double after = segmenterLoss(net, batch);
  EXPECT_LT(after, 0.6 * before) << "loss " << before << " -> " << after;
  EXPECT_GT(log.back().accuracy, log.front().accuracy);
}

TEST(PointNetSegmenter, WeightsSurviveSavingAndABadFileIsRefusedByName) {
  const PointNetSegmenter net(tinyNetwork(), 5);
  ToyPointOptions options;
  options.points = 300;
  const std::vector<PointCloud> clouds = {toyPoints(makeToyModel(2), options)};
  const fs::path dir = fs::temp_directory_path() / ("plush_segmenter_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  net.save((dir / "net.pt").string());
  const PointNetSegmenter loaded = PointNetSegmenter::load((dir / "net.pt").string());
  EXPECT_EQ(loaded.parameterCount(), net.parameterCount());
  EXPECT_EQ(loaded.size().mlp2, tinyNetwork().mlp2);
  EXPECT_EQ(loaded.probabilities(clouds), net.probabilities(clouds));
  std::ofstream(dir / "bad.pt") << "not weights";
  try {
    PointNetSegmenter::load((dir / "bad.pt").string());
    ADD_FAILURE() << "a text file loaded as weights";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pt"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// The shipped weights on held-out toys: docs/segmenter.md has the figures of 20.
TEST(LearnedParts, TheShippedSegmenterFindsTheHeldOutToysParts) {
  const PointNetSegmenter& net = shippedSegmenter();
  double smoothAgreement = 0.0;
  const std::vector<unsigned> seeds = {2, 6, 9};
  for (unsigned seed : seeds) {
    const Toy toy = makeToy(seed);
    const MeshTopology topo = buildTopology(toy.united);
    const LearnedParts parts = segmentLearned(toy.united, topo, net);
    EXPECT_EQ(parts.up, "+y");
    std::vector<int> category(parts.facePart.size());
    for (std::size_t f = 0; f < category.size(); ++f) category[f] = parts.partCategory[parts.facePart[f]];
    EXPECT_GT(labelAgreement(toy.united, parts.facePart, toy.facePart), 0.95) << "toy " << seed;
    EXPECT_GT(areaShare(toy.united, category, categoriesOf(toy, toy.facePart)), 0.95) << "toy " << seed;
    // Smooth junctions: the creases filled with fillets.
    const TriMesh smooth = blendJunctions(toy.united, toy.model, 0.06);
    const LearnedParts smoothParts = segmentLearned(smooth, buildTopology(smooth), net);
    smoothAgreement += labelAgreement(smooth, smoothParts.facePart, labelFacesByPart(smooth, toy.model)) / seeds.size();
  }
  EXPECT_GT(smoothAgreement, 0.93);
}

TEST(LearnedParts, AToyStandingOnAnotherAxisIsReadTheRightWayUp) {
  const Toy toy = makeToy(2);
  TriMesh turned = toy.united;
  // Up +y becomes up +z.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (auto& p : turned.positions) p = r * p;
  const MeshTopology topo = buildTopology(turned);
  const LearnedParts parts = segmentLearned(turned, topo, shippedSegmenter());
  EXPECT_EQ(parts.up, "+z");
  EXPECT_GT(labelAgreement(turned, parts.facePart, toy.facePart), 0.95);
  // The same mesh gives the same parts.
  EXPECT_EQ(segmentLearned(turned, topo, shippedSegmenter()).facePart, parts.facePart);
}
