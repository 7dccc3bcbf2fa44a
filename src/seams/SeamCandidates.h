// Seam candidates: the union of structural, segmentation and texture seams
// (seed chapters 3 and 5.2), as kinds per mesh edge.
#pragma once

#include "seams/SeamGraph.h"

#include <cstdint>
#include <vector>

namespace plush {

struct SeamCandidateInput {
  const TriMesh* mesh = nullptr;
  const MeshTopology* topo = nullptr;
  std::vector<double> w;              // seam cost per topology edge (lower is better)
  std::vector<int> extremePoints;     // vertices
  std::vector<int> facePart;          // segmentation part per triangle; empty: none
  int threads = 2;
};

struct SeamCandidateSet {
  std::vector<std::uint8_t> edgeKinds;  // SeamKind bits per topology edge, 0: no seam
  int structuralPaths = 0;              // shortest paths found between extreme points
};

/// Texture seams come from mesh->faceLabel (edges between different labels).
SeamCandidateSet buildSeamCandidates(const SeamCandidateInput& input);

/// Edges whose two faces have different values of `faceValue`.
std::vector<int> boundaryEdgesBetween(const MeshTopology& topo, const std::vector<int>& faceValue);

}  // namespace plush
