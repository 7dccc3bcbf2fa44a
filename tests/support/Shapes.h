// Analytic test shapes made in code, with known answers.
#pragma once

#include "flatten/Patch.h"
#include "mesh/TriMesh.h"

#include <functional>

namespace plush::shapes {

/// Icosahedron subdivided `level` times, projected to the sphere:
/// 10 * 4^level + 2 vertices (level 5: 10242).
TriMesh icosphere(int level, double radius = 1.0);

/// The icosphere scaled to semi-axes (a, b, c) along x, y, z.
TriMesh ellipsoid(int level, double a, double b, double c);

/// Surface of a region star-shaped about the origin given by its signed
/// distance (negative inside): the icosphere's directions are pushed out to
/// the boundary, then the mesh is remeshed isotropically to `edgeLength`.
TriMesh starShaped(const std::function<double(const Eigen::Vector3d&)>& signedDistance,
                   double maxRadius, double edgeLength, int level = 6);

/// Capsule around the z axis: a cylinder of `radius` from z = -h to z = h with
/// hemispherical caps (total length 2h + 2 radius).
TriMesh capsule(double halfLength, double radius, double edgeLength);

/// A can around the z axis: a tube of `radius` from z = -h to z = h with
/// flat ends.
TriMesh can(double halfLength, double radius, double edgeLength);

/// Six capsules from the origin along +-x, +-y, +-z, tips at distance
/// `armLength` + `radius` from the origin.
TriMesh capsuleStar(double armLength, double radius, double edgeLength);

/// Torus around the z axis (genus 1): `nu` x `nv` quads split in two.
TriMesh torus(double majorRadius, double minorRadius, int nu, int nv);

/// Latitude-longitude sphere of radius 1: `rings` (even) bands from pole to
/// pole, `sectors` around; its equator is a loop of edges on z = 0.
TriMesh uvSphere(int rings, int sectors);

/// An open tube of `nu` x `nv` quads around the z axis, `sweep` radians
/// round (less than 2 pi: a developable disk).
TriMesh openTube(double radius, double height, int nu, int nv, double sweep);

/// The faces of `mesh` whose centroid `keep` accepts, as a patch.
Patch facesWhere(const TriMesh& mesh, const std::function<bool(const Eigen::Vector3d&)>& keep);

/// Mean edge length.
double meanEdgeLength(const TriMesh& mesh);

}  // namespace plush::shapes
