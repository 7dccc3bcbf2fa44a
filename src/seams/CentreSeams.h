// Centre seams: on a mirror-symmetric toy a plush designer puts a
// centre-front and a centre-back seam on the mirror plane, so that the
// pieces are left and right halves (the seams of the rest may still differ
// from side to side).
#pragma once

#include "mesh/MeshTopology.h"
#include "fields/MirrorPlane.h"

#include <vector>

namespace plush {

/// A loop of edges along the plane's longest section through the mesh: the
/// W-shortest paths between points of the section about every 1/24 of it,
/// an edge paying for its distance from the plane so the loop stays on it.
/// Topology edge indices, ascending; empty when the plane does not cut the
/// mesh in a closed loop of at least 8 crossed edges.
std::vector<int> centreSeamEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const MirrorPlane& plane);

}  // namespace plush
