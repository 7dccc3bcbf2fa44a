// Part segmentation by the point network (seed 001, section 4.1): points
// drawn over the model, a part category per point from PointNetSegmenter,
// faces given the categories of the points on and near them, connected
// regions of one category as the parts, then their boundaries refined by
// the graph cut (parts/RefineSegmentation).
#pragma once

#include "learn/PointNetSegmenter.h"
#include "mesh/MeshTopology.h"

#include <string>
#include <vector>

namespace plush {

struct LearnedPartsOptions {
  int points = 1024;          // per cloud, as the network was trained
  int clouds = 4;             // clouds drawn over the model in the chosen frame, their votes summed
  int smoothingRounds = 8;    // face probabilities averaged with their neighbours', carrying votes to faces no point fell on
  double minPartArea = 0.004;  // regions below this share of the surface join a neighbour (an ear is about 1 %)
  bool refine = true;         // the graph cut along the boundaries
  double probabilityWeight = 0.25;  // of the faces' -log probabilities in the cut, against edge capacities of at most 1
};

struct LearnedParts {
  std::vector<int> faceCategory;  // PartCategory per triangle
  std::vector<int> roughPart;     // connected regions of one category, small ones merged, numbered by first face
  std::vector<int> facePart;      // roughPart refined by the graph cut (the same when not refined)
  std::vector<int> partCategory;  // per part: the category most of its area has
  int parts = 0;
  std::string up;                 // the model's axis the network read as up: "+y", "-z", ...
  double confidence = 0.0;        // mean largest probability of a point in that frame
};

/// The toy generator's up is +y; a model may stand on any axis, so the
/// network reads the model with each of the six axes up and the frame it
/// is surest in wins (ties: the earlier of +y, -y, +z, -z, +x, -x).
/// Deterministic for a mesh: the points are drawn from fixed seeds.
LearnedParts segmentLearned(const TriMesh& mesh, const MeshTopology& topo, const PointNetSegmenter& net,
                            const LearnedPartsOptions& options = {});

/// resources/segmenter/pointnet.pt of the source tree (the shipped weights).
std::string shippedSegmenterPath();

/// The shipped segmenter, loaded once (thread-safe); throws InvalidInput
/// naming the file when it is missing or not a segmenter.
const PointNetSegmenter& shippedSegmenter();

}  // namespace plush
