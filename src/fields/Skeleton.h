// The skeleton stage: curve skeleton, straight bones, smooth vertex-bone
// weights and the per-vertex bone axis (DESIGN.md section 4, "Skeleton").
#pragma once

#include "fields/BoneWeights.h"
#include "fields/CurveSkeleton.h"
#include "fields/SkeletonBones.h"

#include <vector>

namespace plush {

struct SkeletonOptions {
  double boneTolerance = 0.02;  // Douglas-Peucker tolerance, fraction of the bounding-box diagonal
  double smoothing = 0.03;      // weight diffusion length, fraction of the bounding-box diagonal
};

struct SkeletonField {
  CurveSkeleton curve;
  BoneSet bones;
  VertexBoneWeights weights;
  std::vector<Eigen::Vector3d> vertexAxis;  // structure-tensor average of the vertex's bone axes
  std::vector<double> vertexAgreement;      // sum_i w_i |cos phi_i| at the vertex
};

/// Input: closed, oriented manifold mesh. Throws SolverFailure.
SkeletonField computeSkeleton(const TriMesh& mesh, const SkeletonOptions& options = {});

}  // namespace plush
