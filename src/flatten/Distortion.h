// How far a flattening is from its 3D piece.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace plush {

struct FlatteningQuality {
  double area3d = 0.0, area2d = 0.0;
  double areaChange = 0.0;       // |A2D - A3D| / A3D
  /// Area-weighted mean of |A2D/A3D - 1| over triangles: unlike areaChange,
  /// stretch in one place cannot hide shrinkage in another.
  double meanAreaDistortion = 0.0;
  int flippedTriangles = 0;      // signed 2D area <= 0
  std::vector<double> triangleAreaRatio;  // A2D / A3D per triangle (AreaDistortion)
};

/// Signed area of triangle `t` under `uv` (positive: counter-clockwise).
inline double flatTriangleArea(const std::vector<Eigen::Vector2d>& uv, const std::array<int, 3>& t) {
  const Eigen::Vector2d e1 = uv[t[1]] - uv[t[0]], e2 = uv[t[2]] - uv[t[0]];
  return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

FlatteningQuality measureFlattening(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv);

/// The edge-length deformation rate of a flattening (the mass-spring
/// paper's measure): sum over edges |l2D - l3D| / sum l3D, each edge once.
double edgeDeformationRate(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv);

}  // namespace plush
