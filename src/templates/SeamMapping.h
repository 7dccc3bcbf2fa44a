// Seam mapping through spherical parameterization (the data-driven paper's
// section 5.3): a template and a component are both mapped to the unit
// sphere (templates/SphericalMap), the template's sphere is turned onto the
// component's, and each seam point goes template surface -> template sphere
// -> component sphere -> component surface.
//
// The turn: the PCA frames of the match (ComponentDescriptor's signed
// permutation) give a first rotation, because the conformalized flow keeps
// a surface's orientation about its centroid; the structure lines' centres
// on the two spheres then refine it (weighted Kabsch, with the six axis
// directions as weak anchors, so a part with one structure line keeps its
// PCA turn about that line).
#pragma once

#include "templates/ComponentDescriptor.h"
#include "templates/SeamTemplate.h"

#include <vector>

namespace plush {

/// A closed mesh with what mapping needs: its sphere, its descriptor and its
/// structure lines (vertex loops).
struct MappableComponent {
  const TriMesh* mesh = nullptr;
  const std::vector<Eigen::Vector3d>* onSphere = nullptr;  // per vertex, unit
  const ComponentDescriptor* descriptor = nullptr;
  const std::vector<std::vector<int>>* structureLines = nullptr;
};

/// The rotation taking template sphere directions to component sphere directions.
Eigen::Matrix3d alignSpheres(const MappableComponent& from, const MappableComponent& to, const TemplateMatch& match);

/// Each polyline of `seams` (points on from.mesh) as points on to.mesh.
std::vector<std::vector<SurfacePoint>> mapSeams(const std::vector<std::vector<SurfacePoint>>& seams,
                                                const MappableComponent& from, const MappableComponent& to,
                                                const Eigen::Matrix3d& rotation);

}  // namespace plush
