// Closed surfaces made in code: the icosphere, and the surface of a region
// star-shaped about the origin given by its signed distance. The test shapes
// and the toy generator build on them.
#pragma once

#include "mesh/TriMesh.h"

#include <functional>

namespace plush {

/// Icosahedron subdivided `level` times, projected to the sphere:
/// 10 * 4^level + 2 vertices (level 5: 10242).
TriMesh icosphere(int level, double radius = 1.0);

/// Surface of a region star-shaped about the origin given by its signed
/// distance (negative inside): the icosphere's directions are pushed out to
/// the boundary, then the mesh is remeshed isotropically to `edgeLength`.
TriMesh starShapedSurface(const std::function<double(const Eigen::Vector3d&)>& signedDistance, double maxRadius,
                          double edgeLength, int level = 6);

/// Distance from `p` to the capsule around segment ab of `radius`, signed (negative inside).
double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

}  // namespace plush
