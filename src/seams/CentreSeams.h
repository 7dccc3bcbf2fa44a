// Centre seams: on a mirror-symmetric toy a plush designer puts a
// centre-front and a centre-back seam on the mirror plane, so that the
// pieces are left and right halves (the seams of the rest may still differ
// from side to side).
#pragma once

#include "Choices.h"
#include "mesh/MeshTopology.h"
#include "fields/MirrorPlane.h"

#include <optional>
#include <string>
#include <vector>

namespace plush {

/// The plane `mode` puts centre seams on, if any; `planesFound` (if given)
/// gets the number of the mesh's mirror planes (findMirrorPlanes) that are
/// as good as its best one (0 when it has none, or mode is Off).
std::optional<MirrorPlane> centreSeamPlane(const TriMesh& mesh, CentreSeamMode mode, int* planesFound = nullptr);

/// A loop of edges along the plane's longest section through the mesh: the
/// W-shortest paths between points of the section about every 1/24 of it,
/// an edge paying for its distance from the plane so the loop stays on it.
/// Topology edge indices, ascending; empty when the plane does not cut the
/// mesh in a closed loop of at least 8 crossed edges.
std::vector<int> centreSeamEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const MirrorPlane& plane);

}  // namespace plush
