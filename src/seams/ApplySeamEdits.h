// Seam edits by hand applied around the greedy removal: locks before it
// (the removal keeps a locked segment), removals and restores after it, in
// the order the user made them. Each edit acts on the segment nearest its
// point, and a removal or restore is kept only when the pieces it changes
// pass the removal's own developability test; otherwise it is refused with
// the reason.
#pragma once

#include "seams/SeamEdit.h"
#include "seams/SeamRemoval.h"

#include <cstdint>
#include <vector>

namespace plush {

/// How far (prepared mesh units: the bounding-box diagonal is 1) an edit's
/// point may be from the seam it means.
constexpr double kSeamEditReach = 0.03;

/// The lock edits: the candidate segment nearest each lock point gets
/// kLocked in `kinds`. `outcomes`: one per edit; only the locks' are set.
void lockSeamSegments(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                      const std::vector<int>& nodes, const std::vector<SeamEdit>& edits,
                      std::vector<std::uint8_t>& kinds, std::vector<SeamEditOutcome>& outcomes);

/// The remove and restore edits, in order, on the seams `kept` by the
/// removal: a removal takes the nearest kept segment (and, with
/// options.pruneDarts, the chains it leaves dangling), a restore puts back
/// the nearest segment of `candidates` that is not kept, joined to the kept
/// seams along removed candidates where it ends inside a piece. `outcomes`:
/// one per edit; only the removes' and restores' are set.
void applySeamRemovalsAndRestores(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                  const std::vector<int>& nodes, const std::vector<std::uint8_t>& candidates,
                                  const std::vector<SeamEdit>& edits, const SeamRemovalOptions& options,
                                  std::vector<std::uint8_t>& kept, std::vector<SeamEditOutcome>& outcomes);

}  // namespace plush
