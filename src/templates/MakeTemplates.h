// The template library's generator (`plushlab make-templates`): every
// template is a primitive as the toy generator makes its parts, united with
// the neighbours it meets and componentized as a segmented part would be,
// with its seams drawn as plane sections of its own faces. Deterministic:
// the same library on every run.
#pragma once

#include "templates/SeamTemplate.h"

#include <vector>

namespace plush {

/// The seams of a template: the section of its own faces by the plane
/// normal . x = offset, where every `keep` (m, e) has m . x >= e.
struct SeamPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double offset = 0.0;
  std::vector<std::pair<Eigen::Vector3d, double>> keep;
};

/// The polylines where the plane cuts the first `ownFaces` triangles of `mesh`.
std::vector<std::vector<SurfacePoint>> planeSections(const TriMesh& mesh, int ownFaces, const SeamPlane& plane);

/// The loops of vertices between the first `ownFaces` triangles and the others.
std::vector<std::vector<int>> ownFacesBorder(const TriMesh& mesh, int ownFaces);

/// The whole library (17 templates across the six categories), in a fixed order.
std::vector<SeamTemplate> makeTemplateLibrary();

}  // namespace plush
