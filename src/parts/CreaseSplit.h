// Parts split where they fold inwards: a rough segmentation by the shape
// diameter function merges parts of the same thickness (a head and a body,
// the two legs of a toy, a flat ear and the head it sits on). Each of a
// part's far ends is cut off from the others by the minimum cut of
// FaceGraphCut, which runs along the cheapest concave crease between them;
// the cheapest cut with most of its length on such a crease is kept, and
// the pieces are tried again.
#pragma once

#include "mesh/MeshTopology.h"

#include <vector>

namespace plush {

struct CreaseSplitOptions {
  int ends = 5;                 // (at least 2) far ends of a part (farthest-point sampling), each cut off from the others in turn
  double seedFraction = 0.05;   // the ends: faces within this fraction of the part's extent of those faces
  double creaseDegrees = 15.0;  // a cut edge lies on a crease when its faces fold inwards by more than this
  double minCreaseShare = 0.6;  // a cut is kept when this share of its length lies on creases
  double minPartArea = 0.005;   // and each side has this share of the whole surface
};

/// `facePart`: a part per triangle (non-negative ids). Returns the labels
/// with new ids (after the largest) for the pieces split off. Deterministic.
std::vector<int> splitPartsAtCreases(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                     const CreaseSplitOptions& options = {});

}  // namespace plush
