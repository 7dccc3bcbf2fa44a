// Rough part labels refined along their boundaries by a graph cut (the
// data-driven paper's section 4.1): for each pair of adjacent parts, the
// faces within 0.25 beta of their boundary (beta: the bounding-box diagonal
// of the smaller part) are relabelled by a minimum cut whose capacities are
// small across concave creases, the band's outer faces tied to their parts.
// The max-flow is Boost's Boykov-Kolmogorov. Also the agreement of two
// labellings, to measure a segmentation against known parts.
#pragma once

#include "mesh/MeshTopology.h"

#include <functional>
#include <vector>

namespace plush {

struct RefineOptions {
  double bandFraction = 0.25;  // of the smaller part's bounding-box diagonal
  double concaveMu = 1.0;      // AngDist = mu (1 - cos alpha) across a concave edge
  double convexMu = 0.1;       // and across a convex one
  // Optional: what it costs to give face f part p (a segmenter's
  // -log probability, times a weight against the edges' capacities of at
  // most 1); empty: the cut follows the creases alone.
  std::function<double(int face, int part)> labelCost;
};

/// `facePart`: a part per triangle (any non-negative ids). Returns the
/// refined labels (same ids). Pairs are refined one after the other, in the
/// order of their smallest part ids; deterministic.
std::vector<int> refinePartBoundaries(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                      const RefineOptions& options = {});

/// The whole refinement of rough parts: parts split at their concave
/// creases (parts/CreaseSplit), then every boundary refined as above.
std::vector<int> refineParts(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart);

/// The fraction of the surface area where `predicted` agrees with `truth`
/// once each predicted part is mapped to the true label it overlaps most,
/// and the same with the roles swapped: the smaller of the two (so an
/// over-segmentation is not rewarded, nor an under-segmentation).
double labelAgreement(const TriMesh& mesh, const std::vector<int>& predicted, const std::vector<int>& truth);

}  // namespace plush
