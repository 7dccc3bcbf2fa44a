#include "mesh/Primitives.h"

#include "mesh/MeshRepair.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace plush {

TriMesh icosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  for (const auto& p : std::vector<Eigen::Vector3d>{
           {-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    m.positions.push_back(p.normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return midpoint[key] = m.numVertices() - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : m.triangles) {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles.swap(next);
  }
  for (auto& p : m.positions) p *= radius;
  return m;
}

TriMesh starShapedSurface(const std::function<double(const Eigen::Vector3d&)>& sdf, double maxRadius,
                          double edgeLength, int level) {
  TriMesh m = icosphere(level, 1.0);
  for (auto& p : m.positions) {
    // Star-shaped about the origin: the ray leaves the region exactly once.
    double lo = 0.0, hi = maxRadius;
    for (int i = 0; i < 60; ++i) {
      const double midT = 0.5 * (lo + hi);
      (sdf(midT * p) < 0 ? lo : hi) = midT;
    }
    p = p * (0.5 * (lo + hi));
  }
  remeshIsotropic(m, edgeLength, 5);
  return m;
}

double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double radius) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm() - radius;
}

}  // namespace plush
