// Splits a curve skeleton into straight bones: at junctions (nodes whose
// degree is not 2) and where a chain bends (Douglas-Peucker on the chain).
#pragma once

#include "fields/CurveSkeleton.h"

#include <vector>

namespace plush {

struct Bone {
  Eigen::Vector3d start, end;  // positions of the first and last node
  Eigen::Vector3d direction;   // unit (end - start); a line, the sign means nothing
  std::vector<int> nodes;      // skeleton nodes along the bone, in order
};

struct BoneSet {
  std::vector<Bone> bones;
  std::vector<int> nodeBone;   // the bone each skeleton node is assigned to
  std::vector<int> leaves;     // skeleton nodes of degree 1 (tips of limbs)
};

/// `tolerance`: largest distance (mesh units) of a chain node from its bone.
/// Input: a skeleton with at least one node.
BoneSet splitIntoBones(const CurveSkeleton& skeleton, double tolerance);

}  // namespace plush
