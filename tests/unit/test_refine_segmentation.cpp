// Part segmentation refined by the graph cut, against the toy generator's
// known parts: a boundary pushed off the crease comes back to it, and the
// SDF segmentation of 20 toys agrees better with the parts once refined
// (the figures per toy are printed for the notes).
#include "parts/MakeToy.h"
#include "parts/RefineSegmentation.h"
#include "seams/SegmentationParts.h"

#include <gtest/gtest.h>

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
  std::printf("[ figures  ] toy 2, boundaries pushed 3 rings: agreement %.3f, refined %.3f\n", before, after);
  EXPECT_LT(before, 0.93);
  EXPECT_GT(after, before + 0.03);
  EXPECT_GT(after, 0.95);
  // The labels are the same ids, and a labelling agrees with itself.
  EXPECT_NEAR(labelAgreement(toy.united, toy.facePart, toy.facePart), 1.0, 1e-9);
}

TEST(RefineSegmentation, SdfPartsOfTwentyToysAgreeBetterOnceRefined) {
  double before = 0, after = 0;
  int good = 0, worse = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Toy toy = makeToy(seed);
    const MeshTopology topo = buildTopology(toy.united);
    const SegmentationParts rough = segmentParts(toy.united);
    const std::vector<int> refined = refinePartBoundaries(toy.united, topo, rough.facePart);
    const double b = labelAgreement(toy.united, rough.facePart, toy.facePart);
    const double a = labelAgreement(toy.united, refined, toy.facePart);
    std::printf("[ figures  ] toy %2u: %zu parts, SDF %d parts, agreement %.3f rough, %.3f refined\n", seed,
                toy.model.parts.size(), rough.parts, b, a);
    before += b, after += a;
    good += a >= 0.9;
    worse += a < b - 0.01;
  }
  std::printf("[ figures  ] mean agreement %.3f rough, %.3f refined; %d of 20 toys at 90 %% or more\n", before / 20,
              after / 20, good);
  EXPECT_GT(after, before + 0.02 * 20);  // the cut adds two points on average at least
  EXPECT_GE(good, 12);
  EXPECT_LE(worse, 2);
}
