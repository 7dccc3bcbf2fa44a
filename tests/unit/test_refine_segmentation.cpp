// Part segmentation refined by the graph cut, against the toy generator's
// known parts: a boundary pushed off the crease comes back to it, parts
// merged over a crease are split there, and the SDF segmentation of toys
// agrees with the parts on 90 % of the surface or more once refined.
#include "Shapes.h"
#include "parts/CreaseSplit.h"
#include "parts/MakeToy.h"
#include "parts/MeshUnion.h"
#include "parts/RefineSegmentation.h"
#include "seams/SegmentationParts.h"

#include <gtest/gtest.h>

#include <set>

#include <cstdio>

using namespace plush;

TEST(RefineSegmentation, ABoundaryPushedOffTheCreaseComesBack) {
  const Toy toy = makeToy(2);
  const MeshTopology topo = buildTopology(toy.united);
  // Every part grows three rings of faces into the part next to it with a
  // higher id: the boundaries move off the creases where the parts meet.
  std::vector<int> pushed = toy.facePart;
  for (int ring = 0; ring < 3; ++ring) {
    std::vector<int> next = pushed;
    for (int e = 0; e < topo.numEdges(); ++e) {
      const auto& faces = topo.edgeFaces[e];
      if (faces.size() != 2 || pushed[faces[0]] == pushed[faces[1]]) continue;
      const int low = std::min(pushed[faces[0]], pushed[faces[1]]);
      for (int f : faces) next[f] = std::min(next[f], low);
    }
    pushed.swap(next);
  }
  const double before = labelAgreement(toy.united, pushed, toy.facePart);
  const std::vector<int> refined = refinePartBoundaries(toy.united, topo, pushed);
  const double after = labelAgreement(toy.united, refined, toy.facePart);
  EXPECT_LT(before, 0.93);
  EXPECT_GT(after, before + 0.03);
  EXPECT_GT(after, 0.95);
  // The labels are the same ids, and a labelling agrees with itself.
  EXPECT_NEAR(labelAgreement(toy.united, toy.facePart, toy.facePart), 1.0, 1e-9);
}

TEST(CreaseSplit, ASnowmanSplitsAtItsNeckAndACapsuleStaysWhole) {
  // Two spheres unioned, given as one part: split along the circle where they meet.
  TriMesh head = shapes::icosphere(4, 0.7);
  for (auto& p : head.positions) p.z() += 1.3;
  const LabelledUnion snowman = labelledUnion({shapes::icosphere(4, 1.0), head}, 0.08);
  const MeshTopology topo = buildTopology(snowman.mesh);
  const std::vector<int> one(snowman.mesh.numTriangles(), 0);
  const std::vector<int> split = splitPartsAtCreases(snowman.mesh, topo, one);
  EXPECT_EQ(std::set<int>(split.begin(), split.end()).size(), 2u);
  EXPECT_GT(labelAgreement(snowman.mesh, split, snowman.faceComponent), 0.97);
  // A capsule has no crease: nothing is split off.
  const TriMesh capsule = shapes::capsule(1.0, 0.5, 0.1);
  const std::vector<int> whole = splitPartsAtCreases(capsule, buildTopology(capsule), std::vector<int>(capsule.numTriangles(), 0));
  EXPECT_EQ(std::set<int>(whole.begin(), whole.end()).size(), 1u);
}

TEST(RefineSegmentation, SdfPartsOfToysAgreeBetterOnceRefined) {
  // The refined parts agree with the toy's own on at least 90 % of the
  // surface. The boundary cut alone cannot split parts the SDF merged (a
  // head and a body of one thickness); the crease split before it can.
  // Toys 1, 3 and 5 are the three of toys 1 to 20 whose SDF parts agree
  // least (61 to 68 %), 2 and 7 two it gets nearly right; all twenty are
  // measured by build/tests/segmenter_agreement (docs/segmenter.md).
  const std::vector<unsigned> seeds = {1, 2, 3, 5, 7};
  double before = 0, boundaries = 0, after = 0;
  int good = 0, worse = 0;
  for (unsigned seed : seeds) {
    const Toy toy = makeToy(seed);
    const MeshTopology topo = buildTopology(toy.united);
    const SegmentationParts rough = segmentParts(toy.united);
    const std::vector<int> boundaryCut = refinePartBoundaries(toy.united, topo, rough.facePart);
    const std::vector<int> refined = refineParts(toy.united, topo, rough.facePart);
    const double b = labelAgreement(toy.united, rough.facePart, toy.facePart);
    const double c = labelAgreement(toy.united, boundaryCut, toy.facePart);
    const double a = labelAgreement(toy.united, refined, toy.facePart);
    before += b, boundaries += c, after += a;
    good += a >= 0.9;
    worse += a < b - 0.01;
    EXPECT_GE(a, 0.9) << "toy " << seed;
  }
  EXPECT_GE(boundaries, before);           // the boundary cut alone never loses on average
  EXPECT_GT(after, before + 0.05 * seeds.size());  // split and cut add five points on average at least
  EXPECT_EQ(good, static_cast<int>(seeds.size()));
  EXPECT_EQ(worse, 0);
}
