#include "flatten/Untangle.h"

#include <algorithm>

namespace plush {
namespace {

double signedArea(const std::vector<Eigen::Vector2d>& uv, const std::array<int, 3>& t) {
  const Eigen::Vector2d e1 = uv[t[1]] - uv[t[0]], e2 = uv[t[2]] - uv[t[0]];
  return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

}  // namespace

int untangleFlips(const TriMesh& disk, const std::vector<int>& loop, std::vector<Eigen::Vector2d>& uv) {
  const int n = disk.numVertices();
  std::vector<char> held(n, 0);
  for (int b : loop) held[b] = 1;
  std::vector<std::vector<int>> around(n);  // triangles at each vertex
  for (int t = 0; t < disk.numTriangles(); ++t)
    for (int v : disk.triangles[t]) around[v].push_back(t);
  auto flipped = [&](int t) { return !(signedArea(uv, disk.triangles[t]) > 0); };
  std::vector<int> corners;
  for (int t = 0; t < disk.numTriangles(); ++t)
    if (flipped(t))
      for (int v : disk.triangles[t])
        if (!held[v]) corners.push_back(v);
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  for (int v : corners) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int count = 0;
    for (int t : around[v])
      for (int u : disk.triangles[t])
        if (u != v) centroid += uv[u], ++count;  // each neighbour twice: the two triangles at its edge
    if (count == 0) continue;
    centroid /= count;
    const Eigen::Vector2d from = uv[v];
    for (double step : {1.0, 0.5, 0.25, 0.125}) {
      uv[v] = from + step * (centroid - from);
      if (std::none_of(around[v].begin(), around[v].end(), flipped)) break;
      uv[v] = from;
    }
  }
  return static_cast<int>(std::count_if(disk.triangles.begin(), disk.triangles.end(),
                                        [&](const std::array<int, 3>& t) { return !(signedArea(uv, t) > 0); }));
}

}  // namespace plush
