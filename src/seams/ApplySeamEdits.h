// Seam edits by hand as changes to where the greedy removal starts: a lock
// or a restore makes a seam one the removal keeps (kLocked), a removal takes
// a seam out of the candidates and makes cuts avoid it. The removal then
// finds developable pieces around the edits as it does without them, so an
// edited pattern passes the same checks. A removal whose seam the pieces
// cannot do without (the removal has to cut along it again) is refused.
#pragma once

#include "seams/SeamEdit.h"
#include "seams/SeamRemoval.h"

#include <cstdint>
#include <vector>

namespace plush {

/// How far (prepared mesh units: the bounding-box diagonal is 1) an edit's
/// point may be from the seam it means.
constexpr double kSeamEditReach = 0.03;

struct SeamEditPlan {
  std::vector<std::uint8_t> kinds;             // the removal's start: candidates, locks, without removed seams
  std::vector<double> w;                       // seam cost for cuts: removed seams' edges made dear
  std::vector<std::vector<int>> removedEdges;  // per edit: the edges a removal took (empty for others)
  std::vector<SeamEditOutcome> outcomes;       // per edit
};

/// The edits, in order (the last edit on an edge wins). Locks and removals
/// mean the seam of `unedited` (what the removal keeps without edits: what
/// the user saw) nearest their point, whole from junction to junction; a
/// restore, or a lock with no seam in reach, the nearest candidate not in
/// `unedited`, joined to those seams where it ends inside a piece. Seams
/// with kinds in `keptKinds` (texture) are not removed.
SeamEditPlan planSeamEdits(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                           const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                           const std::vector<std::uint8_t>& unedited, const std::vector<SeamEdit>& edits,
                           std::uint8_t keptKinds);

/// After the removal from plan.kinds kept `kept`: a removal whose edges are
/// seams again is refused, with the reason the pieces there need it.
void judgeSeamRemovals(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& unedited,
                       const std::vector<std::uint8_t>& kept, const SeamRemovalOptions& options, SeamEditPlan& plan);

}  // namespace plush
