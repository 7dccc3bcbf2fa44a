#include "flatten/Distortion.h"

#include <algorithm>

#include <cmath>

namespace plush {

FlatteningQuality measureFlattening(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv) {
  FlatteningQuality q;
  q.triangleAreaRatio.resize(mesh.numTriangles());
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const auto& t = mesh.triangles[f];
    const double a3 = triangleArea(mesh, f);
    const double a2 = flatTriangleArea(uv, t);
    if (!(a2 > 0)) ++q.flippedTriangles;
    q.area3d += a3;
    q.area2d += a2;
    q.triangleAreaRatio[f] = a3 > 0 ? a2 / a3 : 0.0;
    q.meanAreaDistortion += a3 * std::abs(q.triangleAreaRatio[f] - 1.0);
  }
  if (q.area3d > 0) q.meanAreaDistortion /= q.area3d;
  q.areaChange = q.area3d > 0 ? std::abs(q.area2d - q.area3d) / q.area3d : 0.0;
  return q;
}

double edgeDeformationRate(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv) {
  std::vector<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  double change = 0.0, total = 0.0;
  for (const auto& [a, b] : edges) {
    const double l3 = (mesh.positions[a] - mesh.positions[b]).norm();
    change += std::abs((uv[a] - uv[b]).norm() - l3);
    total += l3;
  }
  return total > 0 ? change / total : 0.0;
}

}  // namespace plush
