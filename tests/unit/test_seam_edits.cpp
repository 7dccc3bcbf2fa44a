// Seam edits by hand on the capsule: a restored candidate comes back and its
// removal gives the greedy result again; a removal the developability test
// refuses is refused with the reason; a lock keeps a segment the removal
// would take; edits far from any seam do nothing.
#include "Shapes.h"
#include "Parameters.h"
#include "fields/ConformalFactor.h"
#include "fields/Curvature.h"
#include "fields/EdgeWeights.h"
#include "fields/ExtremePoints.h"
#include "fields/Skeleton.h"
#include "mesh/Errors.h"
#include "mesh/Prepare.h"
#include "pattern/MakePattern.h"
#include "seams/ApplySeamEdits.h"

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
  // The middle vertex of a segment, as an edit's point.
  SeamEdit editAt(SeamEdit::Action action, const SeamSegment& segment) const {
    const Eigen::Vector3d& p = seams().mesh.positions[segment.vertices[segment.vertices.size() / 2]];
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
  std::vector<SeamEditOutcome> apply(const std::vector<SeamEdit>& edits, std::vector<std::uint8_t>& kept) const {
    std::vector<SeamEditOutcome> outcomes;
    applySeamRemovalsAndRestores(seams().mesh, seams().topo, seams().w, request.extremePoints, seams().kinds, edits,
                                 request.removal, kept, outcomes);
    return outcomes;
  }
};

const Capsule& capsule() {
  static const Capsule c;
  return c;
}

}  // namespace

TEST(SeamEdits, RestoringACandidateBringsItBackAndRemovingItUndoesThat) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty()) << "the removal took no candidate segment";
  std::vector<std::uint8_t> kept = c.greedy;
  const SeamEdit restore = c.editAt(SeamEdit::Action::Restore, removed);
  auto outcomes = c.apply({restore}, kept);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_TRUE(outcomes[0].applied) << outcomes[0].message;
  for (int e : removed.edges) EXPECT_EQ(kept[e], c.seams().kinds[e]);
  // Restore, then remove at the same point: the greedy result again.
  kept = c.greedy;
  outcomes = c.apply({restore, c.editAt(SeamEdit::Action::Remove, removed)}, kept);
  ASSERT_EQ(outcomes.size(), 2u);
  EXPECT_TRUE(outcomes[0].applied) << outcomes[0].message;
  EXPECT_TRUE(outcomes[1].applied) << outcomes[1].message;
  EXPECT_EQ(kept, c.greedy);
}

TEST(SeamEdits, RemovingASeamTheRemovalKeptIsRefusedWithTheReason) {
  // At the removal's fixed point every kept segment was tried and refused.
  const Capsule& c = capsule();
  const std::vector<SeamSegment> kept = c.segments(c.greedy);
  ASSERT_FALSE(kept.empty());
  for (const SeamSegment& s : kept) {
    std::vector<std::uint8_t> after = c.greedy;
    const auto outcomes = c.apply({c.editAt(SeamEdit::Action::Remove, s)}, after);
    EXPECT_FALSE(outcomes[0].applied) << outcomes[0].message;
    EXPECT_NE(outcomes[0].message.find("refused"), std::string::npos) << outcomes[0].message;
    EXPECT_NE(outcomes[0].message.find("h = 0.05"), std::string::npos) << outcomes[0].message;
    EXPECT_EQ(after, c.greedy) << "a refused removal changed the seams";
  }
}

TEST(SeamEdits, ALockKeepsASegmentTheRemovalWouldTake) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty());
  std::vector<std::uint8_t> kinds = c.seams().kinds;
  std::vector<SeamEditOutcome> outcomes;
  const std::vector<SeamEdit> lock = {c.editAt(SeamEdit::Action::Lock, removed)};
  lockSeamSegments(c.seams().mesh, c.seams().topo, c.seams().w, c.request.extremePoints, lock, kinds, outcomes);
  ASSERT_TRUE(outcomes[0].applied) << outcomes[0].message;
  removeSeamsGreedily(c.seams().mesh, c.seams().topo, c.seams().w, c.request.extremePoints, kinds, c.request.removal);
  for (int e : removed.edges) EXPECT_TRUE(kinds[e] & kLocked) << "edge " << e;
  // A locked seam is not removed by hand either.
  std::vector<std::uint8_t> after = kinds;
  const auto removal = c.apply({c.editAt(SeamEdit::Action::Remove, removed)}, after);
  EXPECT_FALSE(removal[0].applied);
  EXPECT_NE(removal[0].message.find("locked"), std::string::npos) << removal[0].message;
  EXPECT_EQ(after, kinds);
}

TEST(SeamEdits, AnEditFarFromEverySeamDoesNothing) {
  const Capsule& c = capsule();
  std::vector<std::uint8_t> kept = c.greedy;
  const auto outcomes = c.apply({{SeamEdit::Action::Remove, {5.0, 5.0, 5.0}}, {SeamEdit::Action::Restore, {5.0, 5.0, 5.0}}}, kept);
  EXPECT_FALSE(outcomes[0].applied);
  EXPECT_FALSE(outcomes[1].applied);
  EXPECT_NE(outcomes[0].message.find("no seam"), std::string::npos) << outcomes[0].message;
  EXPECT_EQ(kept, c.greedy);
}

TEST(SeamEdits, ARestoredSeamReachesThePatternWithItsOutcome) {
  const Capsule& c = capsule();
  const SeamSegment removed = c.removedCandidate();
  ASSERT_FALSE(removed.edges.empty());
  PatternRequest edited = c.request;
  edited.seamEdits = {c.editAt(SeamEdit::Action::Restore, removed)};
  const PatternResult before = makePattern(c.request), after = makePattern(edited);
  ASSERT_EQ(after.pattern.seamEdits.size(), 1u);
  EXPECT_TRUE(after.pattern.seamEdits[0].applied) << after.pattern.seamEdits[0].message;
  EXPECT_TRUE(before.pattern.seamEdits.empty());
  EXPECT_GT(after.pattern.seamLengthMm, before.pattern.seamLengthMm + 0.5 * removed.length * after.pattern.mmPerUnit);
  EXPECT_LE(after.pattern.maxAreaChange, 0.05);
  EXPECT_LT(after.pattern.maxSeamMismatch, 0.005);
}

TEST(SeamEdits, ParametersCarryTheEditsAndRefuseBadOnes) {
  Parameters p;
  p.seamEdits = {{SeamEdit::Action::Restore, {0.1, -0.2, 0.3}}, {SeamEdit::Action::Lock, {0.0, 0.5, 0.0}}};
  const Parameters q = parametersFromJson(parametersToJson(p), "project.json");
  EXPECT_EQ(q.seamEdits, p.seamEdits);
  EXPECT_EQ(parametersToJson(Parameters{}).find("seam_edits"), std::string::npos);
  auto message = [](const std::string& text) {
    try {
      parametersFromJson(text, "p.json");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(R"({"seam_edits": [{"action": "cut", "point": [0, 0, 0]}]})").find("seam_edits[0]"), std::string::npos);
  EXPECT_NE(message(R"({"seam_edits": [{"action": "lock", "point": [0, 0]}]})").find("point"), std::string::npos);
  EXPECT_NE(message(R"({"seam_edits": {"action": "lock"}})").find("array"), std::string::npos);
  EXPECT_NE(message(R"({"seam_edits": [{"action": "lock", "point": [0, 0, 0], "pont": 1}]})").find("pont"),
            std::string::npos);
}
