// Parts as connected regions of faces: a labelling split into its connected
// regions, and regions too small to be a part of a toy merged into the
// neighbour they share the longest boundary with. Both segmenters (the shape
// diameter function's and the point network's) end with these.
#pragma once

#include "mesh/MeshTopology.h"

#include <vector>

namespace plush {

/// Connected regions of faces with the same label (across shared edges):
/// a region id per face, numbered by first face. Returns the count.
int connectedRegions(const MeshTopology& topo, const std::vector<int>& label, std::vector<int>& region);

/// Merges regions below `minFraction` of the area, smallest first, each into
/// the neighbour sharing the longest boundary (ties: the lower id); merging
/// a connected region into an adjacent one keeps every region connected.
/// Only a region with no neighbour (a whole small component) can stay small.
/// Renumbers `region` 0..count-1 by first face; returns the count.
int mergeSmallRegions(const TriMesh& mesh, const MeshTopology& topo, double minFraction, int regions,
                      std::vector<int>& region);

}  // namespace plush
