#include "learn/MeshPoints.h"

#include "util/SplitMix.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace plush {

PointCloud surfacePoints(const TriMesh& mesh, int count, std::uint64_t seed, std::vector<int>* face) {
  PointCloud cloud;
  if (face) face->clear();
  const int nf = mesh.numTriangles();
  if (nf == 0 || count <= 0) return cloud;
  std::vector<double> cumulative(static_cast<std::size_t>(nf));
  double total = 0.0;
  for (int f = 0; f < nf; ++f) cumulative[f] = total += triangleArea(mesh, f);
  SplitMix random(seed);
  for (int i = 0; i < count; ++i) {
    const double at = random.uniform(0.0, total);
    const int f = std::min(nf - 1, static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), at) -
                                                     cumulative.begin()));
    double u = random.uniform(0, 1), v = random.uniform(0, 1);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d& a = mesh.positions[t[0]];
    const Eigen::Vector3d p = a + u * (mesh.positions[t[1]] - a) + v * (mesh.positions[t[2]] - a);
    const Eigen::Vector3d n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a).normalized();
    for (int k = 0; k < 3; ++k) {
      cloud.xyz.push_back(static_cast<float>(p[k]));
      cloud.normals.push_back(static_cast<float>(n[k]));
    }
    if (face) face->push_back(f);
  }
  return cloud;
}

void normalizeCloud(PointCloud& cloud) {
  const int n = cloud.size();
  if (n < 2) return;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) lo[k] = std::min<double>(lo[k], cloud.xyz[3 * i + k]), hi[k] = std::max<double>(hi[k], cloud.xyz[3 * i + k]);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  double reach = 0.0;
  for (int i = 0; i < n; ++i) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) d2 += (cloud.xyz[3 * i + k] - centre[k]) * (cloud.xyz[3 * i + k] - centre[k]);
    reach = std::max(reach, d2);
  }
  reach = std::sqrt(reach);
  if (!(reach > 0)) return;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) cloud.xyz[3 * i + k] = static_cast<float>((cloud.xyz[3 * i + k] - centre[k]) / reach);
}

void rotateCloud(PointCloud& cloud, const Eigen::Matrix3d& rotation) {
  for (std::vector<float>* values : {&cloud.xyz, &cloud.normals})
    for (std::size_t i = 0; i + 2 < values->size(); i += 3) {
      const Eigen::Vector3d turned = rotation * Eigen::Vector3d((*values)[i], (*values)[i + 1], (*values)[i + 2]);
      for (int k = 0; k < 3; ++k) (*values)[i + k] = static_cast<float>(turned[k]);
    }
}

}  // namespace plush
