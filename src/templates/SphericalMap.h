// Spherical parameterization of a closed genus-0 surface, and point location
// on the sphere: a template component's seam curves reach a query component
// through the sphere (data-driven plush patterns, section 5.3).
//
// Method: conformalized mean curvature flow (Kazhdan, Solomon, Ben-Chen 2012,
// "Can mean-curvature flow be modified to be non-singular?"):
//   (M_t + dt C_0) x_{t+1} = M_t x_t,
// C_0 the cotan stiffness of the input (fixed, positive semi-definite, see
// fields/Laplacian.h; the paper's L is -C_0) and M_t the mixed Voronoi areas
// of the current surface. After every step the surface is re-centred at its
// area centroid and rescaled to unit area. Once round (or settled), every
// vertex is projected to the unit sphere about the centroid; spherical
// triangles that the projection leaves flipped are repaired by spherical Tutte smoothing
// (vertices moved to the normalised mean of their neighbours) around them.
//
// Inputs: a closed, connected, edge-manifold mesh with V - E + F = 2,
//   triangles counter-clockwise seen from outside (positive signed volume).
// Outputs: a unit vector per vertex. With flippedTriangles == foldedVertices
//   == 0 the spherical triangles tile the sphere once, so every direction
//   lies in exactly one (up to shared edges) and SphereLocator inverts the map.
#pragma once

#include "mesh/SurfacePoint.h"
#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace plush {

struct SphericalMapOptions {
  int maxFlowSteps = 50;
  // Flow time per step, in units of the surface area: the flow runs on the
  // surface scaled to unit area (diffusion time has units of length^2). The
  // step is implicit, so it is stable at any size; larger steps round the
  // surface in fewer steps (a sphere's squared radius, 1 / (4 pi) = 0.08 at
  // unit area, shrinks at rate 4 under mean curvature flow).
  double timeStep = 0.05;
  // The flow stops when (max - min) / mean of |x - centroid| is below this,
  // or when no vertex's direction from the centroid moved more than `settled`
  // radians in a step: the discrete flow's fixed point is round only to about
  // 1 % (C_0 is the input's, not a sphere's), and it spirals towards it.
  double roundness = 1e-3;
  double settled = 1e-4;
  int maxRepairSweeps = 200;
};

struct SphericalMap {
  std::vector<Eigen::Vector3d> onSphere;  // unit vectors, per vertex
  int flowSteps = 0;
  double radiusSpread = 0;  // (max - min) / mean of |x - centroid| when the flow stopped
  // After the projection: spherical triangles with det(a, b, c) <= 0 (or
  // whose flat plane passes within 1e-6 of the centre: a triangle across half
  // the sphere), and vertices whose star does not wind exactly once around
  // them (a star wrapped twice has only positive triangles but covers the
  // sphere twice).
  int flippedBeforeRepair = 0;
  int foldedBeforeRepair = 0;
  int repairSweeps = 0;
  // The same after the repair. Both 0 (unless the repair gave up): the map is one-to-one.
  int flippedTriangles = 0;
  int foldedVertices = 0;
  // Mean over triangles of |log(sphere share / surface share)|, the shares
  // being the triangle's spherical area (spherical excess) over 4 pi and its
  // surface area over the total. 0 for an area-preserving map.
  double areaDistortion = 0;
};

/// Throws InvalidInput when the mesh is not closed, not edge-manifold, not
/// connected, has Euler characteristic other than 2, or is inside out.
SphericalMap sphericalMap(const TriMesh& closedGenus0, const SphericalMapOptions& options = {});

/// Signed area of the spherical triangle abc (unit vectors), positive when
/// counter-clockwise seen from outside; the areas of a tiling sum to 4 pi.
double sphericalTriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Point location on a spherical map: a (theta, phi) bucket grid holding each
/// spherical triangle in the cells its bounding cap touches.
class SphereLocator {
 public:
  SphereLocator(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& onSphere);

  /// The spherical triangle containing the ray from the origin along
  /// `direction` (any length > 0), with the barycentric coordinates of the
  /// ray's hit on the flat triangle through its three unit vectors. When no
  /// triangle contains it (flips left by the map), the nearest one with the
  /// barycentrics clamped to >= 0. Throws InvalidInput for a zero or
  /// non-finite direction.
  SurfacePoint locate(const Eigen::Vector3d& direction) const;

 private:
  int cellOf(const Eigen::Vector3d& unit) const;
  bool inside(int face, const Eigen::Vector3d& d, Eigen::Vector3d& weights) const;

  std::vector<std::array<int, 3>> triangles_;
  std::vector<Eigen::Vector3d> onSphere_;
  int rows_ = 1, columns_ = 1;
  std::vector<int> cellStart_;  // CSR: faces of cell k are cellFaces_[cellStart_[k] .. cellStart_[k + 1])
  std::vector<int> cellFaces_;
};

}  // namespace plush
