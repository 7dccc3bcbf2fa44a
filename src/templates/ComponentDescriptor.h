// The component descriptor and the similarities of template retrieval (the
// data-driven paper's section 5.2, equations 5 to 7).
//
// A component is normalised by PCA: centred at its area centroid, turned to
// its principal axes (largest spread first, right-handed) and scaled so its
// farthest vertex is at distance 1. Then
//   shape f_i:      the farthest distance from the centre along the 20
//                   vertex directions of a regular dodecahedron, the vector
//                   scaled to unit length (so sum |f_A - f_B| <= 2 sqrt 10,
//                   the bound equation 6 divides by);
//   structure C_n:  the centre of each structure line (where the component
//                   meets a neighbour), in the normalised frame.
//   shape similarity     = 100 (1 - sum_i |f_i^A - f_i^B| / (2 sqrt 10))      (6)
//   structure similarity = 100 (1 - (1/2N_A) sum_n min_m |C_n^A - C_m^B|)    (7)
// Equation 7 as printed is one-sided (every line of A to its nearest in B);
// we take the mean of A-to-B and B-to-A, so a template with extra lines is
// not as good as one with the same lines. With no lines on either side the
// structure similarity is 100, with lines on one side only 0.
// PCA leaves each axis's sign open, and on a roundish part (a head) the
// order of its axes too: a match is the best of the 48 signed permutations
// of the axes (mirror images included: a left and a right arm share
// designs). The dodecahedron's directions are closed under sign flips and
// cyclic permutations; an odd permutation takes them to their x-y swapped
// twins, so f is also measured along those 20 (shapeSwapped). The paper does
// not say how the two similarities combine; templates are ranked by
// 0.7 shape + 0.3 structure, the share of shape that picked the right
// category most often: short arms look like snouts by shape alone, oblique
// limb roots like ears by structure alone.
#pragma once

#include "mesh/TriMesh.h"

#include <array>
#include <vector>

namespace plush {

struct ComponentFrame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: principal axes, largest spread first
  double radius = 1.0;                                  // farthest vertex from the centre

  /// A point in the normalised frame.
  Eigen::Vector3d normalised(const Eigen::Vector3d& p) const { return axes.transpose() * (p - center) / radius; }
};

struct ComponentDescriptor {
  ComponentFrame frame;
  std::array<double, 20> shape{};                 // unit length
  std::array<double, 20> shapeSwapped{};          // along the directions with x and y swapped, unit length
  std::vector<Eigen::Vector3d> structureCentres;  // normalised frame
};

/// The 20 directions (unit vectors of the dodecahedron's vertices).
const std::array<Eigen::Vector3d, 20>& descriptorDirections();

/// PCA frame of a closed mesh (area-weighted).
ComponentFrame principalFrame(const TriMesh& mesh);

/// `structureLines`: each a loop of points on the component.
ComponentDescriptor describeComponent(const TriMesh& mesh, const std::vector<std::vector<Eigen::Vector3d>>& structureLines);

struct TemplateMatch {
  int index = -1;                                     // into the library
  double shape = 0.0, structure = 0.0, score = 0.0;   // similarities (100: the same); score 0.7 shape + 0.3 structure
  // The query's axes as the match turns them (a signed permutation):
  // query point y (normalised frame) corresponds to template point flip * y.
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
};

/// Similarity of query `a`, its normalised frame turned by `flip` (a signed permutation), against template `b`.
TemplateMatch compareComponents(const ComponentDescriptor& a, const ComponentDescriptor& b, const Eigen::Matrix3d& flip);

/// The best of the 48 signed permutations of `query` against `candidate`.
TemplateMatch bestMatch(const ComponentDescriptor& query, const ComponentDescriptor& candidate);

/// The `count` best templates for `query`, best first (ties by index).
std::vector<TemplateMatch> retrieveTemplates(const ComponentDescriptor& query,
                                             const std::vector<ComponentDescriptor>& library, int count = 4);

}  // namespace plush
