// The greedy removal run a second time, from its own seams pulled taut.
//
// The removal judges its pieces on the mesh refined along the candidates.
// Pulled taut at the end, a seam that the removal joined at a kink, or one
// across a coarse mesh's faces, takes curvature from one piece to the next;
// pieces fail the check and their seams go back on their mesh edges, so
// the seams ship longer than they would taut. Run again on the mesh
// refined along the taut seams, the removal cuts the pieces that
// fail there and takes away what it can, judging the pieces as they will be
// cut. Its seams are kept when they come out shorter.
#pragma once

#include "seams/SeamRemoval.h"
#include "seams/SmoothSeams.h"

#include <cstdint>
#include <vector>

namespace plush {

/// The second removal runs when the first one's seams shipped at least this
/// much longer than pulled taut: below it there is little to take back, and
/// a toy whose seams ship taut would pay a whole removal for nothing.
constexpr double kSecondRemovalOverTaut = 1.02;

/// ... and on meshes of at most this many triangles (the candidates' mesh):
/// it is a whole removal again, costliest on large meshes, and on those it
/// gave no shorter seams.
constexpr int kSecondRemovalUpToTriangles = 40000;

struct TautSeamRemoval {
  bool tried = false;        // it ran (the first's seams were long enough over taut, the mesh small enough)
  bool taken = false;        // its seams came out shorter: `seams` holds them
  SmoothedSeamMesh seams;    // with tried: its seams, smoothed and checked as the first's were
  SeamRemovalStats stats;    // with tried: the second removal's
  double lengthFirst = 0.0;  // seam length as shipped (mesh units): the first removal's
  double lengthSecond = 0.0; // and the second's (with tried)
};

/// `mesh`, `topo`: the mesh the first removal ran on, `w` the seam cost it
/// used; `kept`: the seams it kept there (per edge of `topo`); `shipped`:
/// those smoothed with the piece check, by `smoothing` (verifyPieces on),
/// what would ship without a second removal. `removal`: the first
/// removal's options; the second takes the same, with no seam moves (there
/// they shorten the seams little and cost time, also on a model that keeps
/// its first removal).
/// `nodes`: the extreme points.
TautSeamRemoval removeAgainOnTautSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<std::uint8_t>& kept, const SmoothedSeamMesh& shipped,
                                     const std::vector<int>& nodes, const SeamRemovalOptions& removal,
                                     const SmoothSeamsOptions& smoothing);

}  // namespace plush
