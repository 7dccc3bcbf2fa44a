// A mesh remeshed isotropically to about `vertices` vertices (a closed mesh
// has F = 2V; the edge length is that of equilateral triangles of the mean
// area), for the benchmarks of how the time grows with the mesh.
#pragma once

#include "mesh/MeshRepair.h"
#include "mesh/TriMesh.h"

#include <Eigen/Geometry>

#include <cmath>

namespace plush {

inline TriMesh remeshedToVertices(TriMesh mesh, double vertices) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).norm();
  const double triangleArea = area / (2.0 * vertices);
  remeshIsotropic(mesh, std::sqrt(4.0 * triangleArea / std::sqrt(3.0)));
  ensureFaceArrays(mesh);
  return mesh;
}

}  // namespace plush
