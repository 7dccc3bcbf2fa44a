// A point on a triangle mesh: a triangle and barycentric coordinates in it.
#pragma once

#include "mesh/TriMesh.h"

namespace plush {

struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Constant(1.0 / 3.0);  // sums to 1
};

/// The 3D position of `p` on `mesh`.
inline Eigen::Vector3d surfacePosition(const TriMesh& mesh, const SurfacePoint& p) {
  const auto& t = mesh.triangles[p.face];
  return p.barycentric[0] * mesh.positions[t[0]] + p.barycentric[1] * mesh.positions[t[1]] +
         p.barycentric[2] * mesh.positions[t[2]];
}

}  // namespace plush
