// Moves a mesh to its centroid and scales it to unit bounding-box diagonal, so
// that every field is computed at one scale whatever the file's units.
#pragma once

#include "mesh/TriMesh.h"

namespace plush {

/// normalized = (original - center) * scale
struct NormalizeTransform {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double scale = 1.0;
  Eigen::Vector3d toOriginal(const Eigen::Vector3d& p) const { return p / scale + center; }
};

/// Area-weighted surface centroid; precondition: non-degenerate triangles.
Eigen::Vector3d surfaceCentroid(const TriMesh& mesh);

/// Bounding-box diagonal length of the vertices.
double boundingBoxDiagonal(const TriMesh& mesh);

/// Applies the transform in place and returns it.
NormalizeTransform normalizeToUnitDiagonal(TriMesh& mesh);

}  // namespace plush
