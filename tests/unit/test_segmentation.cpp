// SDF segmentation parts: limbs come apart from the body, parts are connected
// and not tiny, and the result is reproducible.
#include "Shapes.h"
#include "mesh/Errors.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"
#include "mesh/Prepare.h"
#include "parts/RefineSegmentation.h"
#include "seams/Pieces.h"
#include "seams/SeamCandidates.h"
#include "seams/SegmentationParts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace plush;

namespace {

// Every part id is in range, and each part is one edge-connected set of faces.
void expectValidParts(const TriMesh& mesh, const SegmentationParts& s) {
  ASSERT_EQ(static_cast<int>(s.facePart.size()), mesh.numTriangles());
  ASSERT_EQ(static_cast<int>(s.sdf.size()), mesh.numTriangles());
  ASSERT_GE(s.parts, 1);
  const MeshTopology topo = buildTopology(mesh);
  std::vector<int> seen(s.parts, 0);
  for (int p : s.facePart) {
    ASSERT_GE(p, 0);
    ASSERT_LT(p, s.parts);
  }
  // Numbered by first face: part ids appear in increasing order of first use.
  int next = 0;
  for (int p : s.facePart)
    if (!seen[p]) {
      EXPECT_EQ(p, next++);
      seen[p] = 1;
    }
  EXPECT_EQ(next, s.parts);
  // Connected: cut along the part boundaries, the surface falls into as
  // many face components as there are parts.
  std::vector<std::uint8_t> boundary(topo.numEdges(), 0);
  for (int e : boundaryEdgesBetween(topo, s.facePart)) boundary[e] = 1;
  EXPECT_EQ(findPieces(topo, mesh.numTriangles(), boundary).count(), s.parts) << "some part is not edge-connected";
  for (double v : s.sdf) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

void expectNoSmallPart(const TriMesh& mesh, const SegmentationParts& s, double minFraction) {
  std::vector<double> area(s.parts, 0.0);
  double total = 0.0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    area[s.facePart[f]] += triangleArea(mesh, f);
    total += triangleArea(mesh, f);
  }
  for (int p = 0; p < s.parts; ++p) EXPECT_GE(area[p], minFraction * total) << "part " << p;
}

PreparedMesh loadSample(const std::string& name) {
  return prepareMesh(readMesh(std::string(PLUSH_SAMPLES_DIR) + "/" + name), name);
}

bool sampleExists(const std::string& name) {
  return std::filesystem::exists(std::string(PLUSH_SAMPLES_DIR) + "/" + name);
}

}  // namespace

TEST(Segmentation, CapsuleStarSeparatesTheArmsFromTheCentre) {
  const TriMesh star = shapes::capsuleStar(1.0, 0.22, 0.04);
  const SegmentationOptions options;
  const SegmentationParts s = segmentParts(star, options);
  expectValidParts(star, s);
  expectNoSmallPart(star, s, options.minPartArea);
  EXPECT_GE(s.parts, 4);
  // Once refined as the seam stage refines them (split at creases, the
  // boundaries cut), the tips of the six arms lie in at least four different
  // parts, and none of them in the part of the centre. (The SDF alone leaves
  // some arms with the centre: all arms have the centre's thickness.)
  const std::vector<int> refined = refineParts(star, buildTopology(star), s.facePart);
  auto partNear = [&](const Eigen::Vector3d& point) {
    int best = 0;
    for (int f = 1; f < star.numTriangles(); ++f) {
      auto centroid = [&](int g) {
        const auto& t = star.triangles[g];
        return (star.positions[t[0]] + star.positions[t[1]] + star.positions[t[2]]) / 3.0;
      };
      if ((centroid(f) - point).norm() < (centroid(best) - point).norm()) best = f;
    }
    return refined[best];
  };
  const int centre = partNear(Eigen::Vector3d(0.22, 0.22, 0.22) / std::sqrt(3.0));
  std::vector<int> tipParts;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d tip = Eigen::Vector3d::Zero();
      tip[axis] = sign * 1.22;
      const int p = partNear(tip);
      EXPECT_NE(p, centre) << "arm tip " << tip.transpose() << " is in the centre's part";
      if (std::find(tipParts.begin(), tipParts.end(), p) == tipParts.end()) tipParts.push_back(p);
    }
  EXPECT_GE(tipParts.size(), 4u);
}

// The SDF's rays run on several threads: the values and parts are the same
// for any count.
TEST(Segmentation, TriceratopsPartsAreConnectedAndReproducibleOnAnyThreads) {
  if (!sampleExists("triceratops.off")) GTEST_SKIP() << "triceratops.off missing: run ./run.sh samples";
  const TriMesh mesh = loadSample("triceratops.off").mesh;
  SegmentationOptions options;
  options.threads = 3;
  const SegmentationParts first = segmentParts(mesh, options);
  options.threads = 1;
  expectValidParts(mesh, first);
  expectNoSmallPart(mesh, first, options.minPartArea);
  EXPECT_GE(first.parts, 3);
  EXPECT_LE(first.parts, 30);

  const SegmentationParts second = segmentParts(mesh, options);
  EXPECT_EQ(second.parts, first.parts);
  EXPECT_EQ(second.facePart, first.facePart);
  EXPECT_EQ(second.sdf, first.sdf);

  const SegmentationParts reused = segmentPartsFromSdf(mesh, first.sdf, options);
  EXPECT_EQ(reused.parts, first.parts);
  EXPECT_EQ(reused.facePart, first.facePart);
  EXPECT_EQ(reused.sdf, first.sdf);
}

TEST(Segmentation, ReusedSdfFollowsOtherOptions) {
  if (!sampleExists("triceratops.off")) GTEST_SKIP() << "triceratops.off missing: run ./run.sh samples";
  const TriMesh mesh = loadSample("triceratops.off").mesh;
  const SegmentationParts base = segmentParts(mesh, {});
  SegmentationOptions coarse;
  coarse.minPartArea = 0.2;  // at most 5 parts can each hold a fifth of the area
  const SegmentationParts merged = segmentPartsFromSdf(mesh, base.sdf, coarse);
  expectValidParts(mesh, merged);
  expectNoSmallPart(mesh, merged, coarse.minPartArea);
  EXPECT_LE(merged.parts, 5);
  EXPECT_LE(merged.parts, base.parts);
  SegmentationOptions all;
  all.minPartArea = 0.0;  // no merging: CGAL's connected segments as they are
  EXPECT_GE(segmentPartsFromSdf(mesh, base.sdf, all).parts, base.parts);
}

TEST(Segmentation, RejectsUnusableArguments) {
  const TriMesh sphere = shapes::icosphere(2);
  SegmentationOptions noClusters;
  noClusters.clusters = 0;
  EXPECT_THROW(segmentParts(sphere, noClusters), InvalidInput);
  EXPECT_THROW(segmentParts(TriMesh{}), InvalidInput);
  const SegmentationOptions defaults;
  EXPECT_THROW(segmentPartsFromSdf(sphere, std::vector<double>(3, 0.5), defaults), InvalidInput);
  EXPECT_THROW(segmentPartsFromSdf(sphere, std::vector<double>(sphere.numTriangles(), 2.0), defaults),
               InvalidInput);
}

TEST(Segmentation, FewDistinctSdfValuesLowerK) {
  // A regular octahedron has (nearly) one SDF value; CGAL's k-means++ used to
  // hang on it with k = 5. A tetrahedron has fewer triangles than clusters.
  TriMesh octahedron;
  octahedron.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octahedron.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  TriMesh tetrahedron;
  tetrahedron.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tetrahedron.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (const TriMesh* mesh : {&octahedron, &tetrahedron}) {
    const SegmentationParts s = segmentParts(*mesh);
    expectValidParts(*mesh, s);
    expectNoSmallPart(*mesh, s, SegmentationOptions().minPartArea);
  }
}
