// Seam edits by hand on the capsule: a restored or locked seam is kept, a
// removed one is gone or the removal is refused with the reason, the last
// edit on a seam wins, edits far from any seam do nothing, and the pieces
// are developable whatever the edits.
#include "SeamDistance.h"
#include "Shapes.h"
#include "fields/ConformalFactor.h"
#include "fields/Curvature.h"
#include "fields/EdgeWeights.h"
#include "fields/ExtremePoints.h"
#include "fields/Skeleton.h"
#include "mesh/MeshTopology.h"
#include "mesh/Prepare.h"
#include "pattern/MakePattern.h"
#include "seams/ApplySeamEdits.h"
#include "seams/Pieces.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

using namespace plush;

namespace {

struct Capsule {
  TriMesh mesh = prepareMesh(shapes::capsule(1.2, 0.4, 0.06), "capsule").mesh;
  PatternRequest request;
  CandidateStage candidates;
  std::vector<std::uint8_t> greedy;  // what the removal keeps, on the candidates' mesh

  Capsule() {
    const MeshTopology topo = buildTopology(mesh);
    const SkeletonField s = computeSkeleton(mesh);
    std::vector<Eigen::Vector3d> axes;
    for (const auto& b : s.bones.bones) axes.push_back(b.direction);
    const EdgeWeightField w = computeEdgeWeights(mesh, topo, computeCurvature(mesh).mean, axes, s.weights);
    request.mesh = &mesh;
    request.w.assign(w.w.data(), w.w.data() + w.w.size());
    for (const auto& e : findExtremePoints(topo, computeConformalFactor(mesh))) request.extremePoints.push_back(e.vertex);
    candidates = findSeamCandidates(request);
    greedy = candidates.seams.kinds;
    removeSeamsGreedily(seams().mesh, seams().topo, seams().w, request.extremePoints, greedy, request.removal);
  }
  const SmoothedSeamMesh& seams() const { return candidates.seams; }
  std::vector<SeamSegment> segments(const std::vector<std::uint8_t>& kinds) const {
    return seamSegments(seams().mesh, seams().topo, kinds, seams().w, request.extremePoints);
  }
  // The midpoint of a segment's middle edge (not a node, which other segments share), as an edit's point.
  SeamEdit editAt(SeamEdit::Action action, const SeamSegment& segment) const {
    const std::size_t k = (segment.vertices.size() - 2) / 2;
    const Eigen::Vector3d p =
        0.5 * (seams().mesh.positions[segment.vertices[k]] + seams().mesh.positions[segment.vertices[k + 1]]);
    return {action, {p.x(), p.y(), p.z()}};
  }
  // A candidate segment the removal took entirely, the longest.
  SeamSegment removedCandidate() const {
    SeamSegment best;
    for (const SeamSegment& s : segments(seams().kinds)) {
      bool gone = true;
      for (int e : s.edges) gone &= greedy[e] == 0;
      if (gone && s.length > best.length) best = s;
    }
    return best;
  }
  // The removal with the edits, as removeSeams runs it: the kept seams and the outcomes.
  std::pair<std::vector<std::uint8_t>, std::vector<SeamEditOutcome>> edited(const std::vector<SeamEdit>& edits) const {
    SeamEditPlan plan = planSeamEdits(seams().mesh, seams().topo, seams().w, request.extremePoints, seams().kinds, greedy,
                                      edits, request.removal.keptKinds);
    std::vector<std::uint8_t> kept = plan.kinds;
    removeSeamsGreedily(seams().mesh, seams().topo, plan.w, request.extremePoints, kept, request.removal);
    judgeSeamRemovals(seams().mesh, seams().topo, greedy, kept, request.removal, plan);
    return {kept, plan.outcomes};
  }
  // Every piece of `kept` passes the removal's test.
  bool allPiecesDevelopable(const std::vector<std::uint8_t>& kept) const {
    const PieceSet pieces = findPieces(seams().topo, seams().mesh.numTriangles(), kept);
    for (const auto& faces : pieces.faces)
      if (!checkPiece(seams().mesh, seams().topo, faces, kept, 0.05, 0.10).ok) return false;
    return true;
  }
};

const Capsule& capsule() {
  static const Capsule c;
  return c;
}

// The distance from `p` to the nearest final seam edge of `result`.
double distanceToSeams(const PatternResult& result, const Eigen::Vector3d& p) {
  return plush::testing::distanceToSeamEdges(result.seamMesh, buildTopology(result.seamMesh), result.seamMeshKinds, p);
}

}  // namespace

TEST(SeamEdits, ARestoredCandidateIsKeptAndThePiecesStayDevelopable) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty()) << "the removal took no candidate segment";
  const auto [kept, outcomes] = c.edited({c.editAt(SeamEdit::Action::Restore, removed)});
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_TRUE(outcomes[0].applied) << outcomes[0].message;
  for (int e : removed.edges) EXPECT_TRUE(kept[e] & kLocked) << "edge " << e;
  EXPECT_TRUE(c.allPiecesDevelopable(kept));
}

TEST(SeamEdits, ARemovedSeamIsGoneOrRefusedWithTheReason) {
  // Each seam the removal keeps, removed by hand: either none of its edges
  // is a seam afterwards, or the removal is refused saying why; the pieces
  // are developable either way.
  const Capsule& c = capsule();
  const std::vector<SeamSegment> kept = c.segments(c.greedy);
  ASSERT_FALSE(kept.empty());
  int removed = 0;
  for (const SeamSegment& s : kept) {
    const auto [after, outcomes] = c.edited({c.editAt(SeamEdit::Action::Remove, s)});
    int back = 0;
    for (int e : s.edges) back += after[e] != 0;
    if (outcomes[0].applied) {
      EXPECT_EQ(back, 0) << outcomes[0].message;
      ++removed;
    } else {
      EXPECT_GT(back, 0) << outcomes[0].message;
      EXPECT_NE(outcomes[0].message.find("refused"), std::string::npos) << outcomes[0].message;
      EXPECT_NE(outcomes[0].message.find("h = 0.05"), std::string::npos) << outcomes[0].message;
    }
    EXPECT_TRUE(c.allPiecesDevelopable(after));
  }
  EXPECT_GT(removed, 0) << "no seam of the capsule could be removed by hand";
}

TEST(SeamEdits, ALockKeepsASegmentTheRemovalWouldTakeAndTheLastEditWins) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty());
  const SeamEdit lock = c.editAt(SeamEdit::Action::Lock, removed);
  auto [kept, outcomes] = c.edited({lock});
  ASSERT_TRUE(outcomes[0].applied) << outcomes[0].message;
  EXPECT_NE(outcomes[0].message.find("candidate"), std::string::npos) << outcomes[0].message;
  for (int e : removed.edges) EXPECT_TRUE(kept[e] & kLocked) << "edge " << e;
  // A lock on a seam the removal keeps locks all of it, junction to junction.
  const SeamSegment seam = c.segments(c.greedy).front();
  std::tie(kept, outcomes) = c.edited({c.editAt(SeamEdit::Action::Lock, seam)});
  ASSERT_TRUE(outcomes[0].applied) << outcomes[0].message;
  for (int e : seam.edges) EXPECT_TRUE(kept[e] & kLocked) << "edge " << e;
  // Lock, then remove the same seam: the removal wins; remove, then lock: the lock.
  const SeamEdit lockSeam = c.editAt(SeamEdit::Action::Lock, seam), removeSeam = c.editAt(SeamEdit::Action::Remove, seam);
  std::tie(kept, outcomes) = c.edited({lockSeam, removeSeam});
  for (int e : seam.edges) EXPECT_FALSE(kept[e] & kLocked);
  std::tie(kept, outcomes) = c.edited({removeSeam, lockSeam});
  EXPECT_FALSE(outcomes[0].applied) << outcomes[0].message;
  for (int e : seam.edges) EXPECT_TRUE(kept[e] & kLocked);
}

TEST(SeamEdits, AnEditFarFromEverySeamDoesNothing) {
  const Capsule& c = capsule();
  const auto [kept, outcomes] =
      c.edited({{SeamEdit::Action::Remove, {5.0, 5.0, 5.0}}, {SeamEdit::Action::Restore, {5.0, 5.0, 5.0}},
                {SeamEdit::Action::Lock, {5.0, 5.0, 5.0}}});
  for (const auto& o : outcomes) {
    EXPECT_FALSE(o.applied);
    EXPECT_NE(o.message.find("no "), std::string::npos) << o.message;
  }
  EXPECT_EQ(kept, c.greedy);
}

TEST(SeamEdits, ARestoredSeamReachesThePatternWithItsOutcome) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty());
  PatternRequest edited = c.request;
  const SeamEdit restore = c.editAt(SeamEdit::Action::Restore, removed);
  edited.seamEdits = {restore};
  const PatternResult before = makePattern(c.request), after = makePattern(edited);
  ASSERT_EQ(after.pattern.seamEdits.size(), 1u);
  EXPECT_TRUE(after.pattern.seamEdits[0].applied) << after.pattern.seamEdits[0].message;
  EXPECT_TRUE(before.pattern.seamEdits.empty());
  // The restored seam is in the pattern: a final seam passes through its
  // middle (on the capsule 0.001 from it), where before the nearest was
  // over 4 times as far as that bound (0.052; an edge is about 0.06). The
  // seam length need not grow by as much: the removal takes other seams
  // around it.
  const Eigen::Vector3d middle(restore.point[0], restore.point[1], restore.point[2]);
  EXPECT_LT(distanceToSeams(after, middle), 0.01);
  EXPECT_GT(distanceToSeams(before, middle), 0.04);
  EXPECT_GT(after.pattern.pieces.size(), before.pattern.pieces.size());
  EXPECT_LE(after.pattern.maxAreaChange, 0.05);
  EXPECT_LT(after.pattern.maxSeamMismatch, 0.005);
}
