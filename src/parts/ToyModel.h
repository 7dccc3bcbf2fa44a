// A toy as plush designers model one: closed primitives (body and head
// ellipsoids, capsule arms, legs and tail, flat ellipsoid ears, a snout),
// with proportions, placements and pose drawn from a seed. The generator of
// test toys for part segmentation (issue "Parts of a toy").
#pragma once

#include "mesh/TriMesh.h"

#include <string>
#include <vector>

namespace plush {

enum class PartCategory { Head, Body, Arm, Leg, Ear, Tail, Nose, Other };

/// "head", "body", "arm", "leg", "ear", "tail", "nose", "other".
const char* partCategoryName(PartCategory category);

struct ToyPart {
  std::string name;  // "body", "arm_left", ...
  PartCategory category = PartCategory::Other;
  enum class Shape { Ellipsoid, Capsule } shape = Shape::Ellipsoid;
  // Ellipsoid: centre, semi-axes along the frame's columns. Capsule: the
  // segment from `center` to `end` and `radii.x()` as its radius.
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
};

struct ToyModel {
  unsigned seed = 0;
  std::vector<ToyPart> parts;  // body first; every other part overlaps the body or the head
};

/// The toy of `seed`: the same seed gives the same toy on every machine (the
/// random numbers are the generator's own, not the standard library's
/// distributions). Up is +y, the face looks along +z.
ToyModel makeToyModel(unsigned seed);

/// Signed distance to the part's surface, negative inside (exact for
/// capsules, a first-order estimate for ellipsoids).
double partSignedDistance(const ToyPart& part, const Eigen::Vector3d& p);

/// The part's closed surface with edges about `edgeLength` long.
TriMesh partSurface(const ToyPart& part, double edgeLength);

/// For each face of `mesh` (the toy's union), the part whose surface its
/// centroid lies on (the smallest |signed distance|).
std::vector<int> labelFacesByPart(const TriMesh& mesh, const ToyModel& toy);

}  // namespace plush
