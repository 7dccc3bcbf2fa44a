#include "flatten/Untangle.h"

#include "flatten/Distortion.h"

#include <algorithm>

namespace plush {

int untangleFlips(const TriMesh& disk, const std::vector<int>& loop, std::vector<Eigen::Vector2d>& uv) {
  const int n = disk.numVertices();
  std::vector<char> held(n, 0);
  for (int b : loop) held[b] = 1;
  std::vector<std::vector<int>> around(n);  // triangles at each vertex
  for (int t = 0; t < disk.numTriangles(); ++t)
    for (int v : disk.triangles[t]) around[v].push_back(t);
  auto flipped = [&](int t) { return !(flatTriangleArea(uv, disk.triangles[t]) > 0); };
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
  return measureFlattening(disk, uv).flippedTriangles;
}

}  // namespace plush
