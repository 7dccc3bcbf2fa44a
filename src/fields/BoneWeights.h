// Smooth vertex-bone weights, as in bone-heat skinning: each bone starts with
// weight 1 on the vertices that the skeleton maps onto it, and the weights are
// diffused over the surface by one implicit heat step (A + t C) w = A w0.
// Per vertex they are normalised to sum to 1 and the 4 largest are kept.
#pragma once

#include "mesh/TriMesh.h"

#include <array>
#include <vector>

namespace plush {

constexpr int kBonesPerVertex = 4;

struct VertexBoneWeights {
  std::vector<std::array<int, kBonesPerVertex>> bone;      // -1 where unused
  std::vector<std::array<double, kBonesPerVertex>> weight; // descending, sum 1
};

/// `vertexBone[v]`: the bone of the skeleton node that v collapsed onto.
/// `smoothingLength`: diffusion length in mesh units (t = length^2).
/// Throws SolverFailure when the factorisation fails.
VertexBoneWeights computeBoneWeights(const TriMesh& mesh, const std::vector<int>& vertexBone,
                                     int numBones, double smoothingLength);

}  // namespace plush
