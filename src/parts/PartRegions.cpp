#include "parts/PartRegions.h"

#include <map>
#include <numeric>

namespace plush {

int connectedRegions(const MeshTopology& topo, const std::vector<int>& label, std::vector<int>& region) {
  region.assign(label.size(), -1);
  int count = 0;
  std::vector<int> stack;
  for (std::size_t seed = 0; seed < label.size(); ++seed) {
    if (region[seed] >= 0) continue;
    region[seed] = count;
    stack.push_back(static_cast<int>(seed));
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e : topo.faceEdges[f])
        for (int g : topo.edgeFaces[e]) {
          if (region[g] >= 0 || label[g] != label[f]) continue;
          region[g] = count;
          stack.push_back(g);
        }
    }
    ++count;
  }
  return count;
}

int mergeSmallRegions(const TriMesh& mesh, const MeshTopology& topo, double minFraction, int regions,
                      std::vector<int>& region) {
  std::vector<double> area(regions, 0.0);
  for (int f = 0; f < mesh.numTriangles(); ++f) area[region[f]] += triangleArea(mesh, f);
  const double minArea = minFraction * std::accumulate(area.begin(), area.end(), 0.0);
  // Shared boundary length per pair of adjacent regions; std::map keeps the
  // iteration order, hence the tie breaking, independent of insertion.
  std::vector<std::map<int, double>> boundary(regions);
  for (int e = 0; e < topo.numEdges(); ++e) {
    const std::vector<int>& faces = topo.edgeFaces[e];
    if (faces.size() != 2 || region[faces[0]] == region[faces[1]]) continue;
    const double length = (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm();
    boundary[region[faces[0]]][region[faces[1]]] += length;
    boundary[region[faces[1]]][region[faces[0]]] += length;
  }
  std::vector<int> into(regions);  // each region's surviving region after the merges
  std::iota(into.begin(), into.end(), 0);
  for (;;) {
    int small = -1;
    for (int p = 0; p < regions; ++p)
      if (!boundary[p].empty() && area[p] < minArea && (small < 0 || area[p] < area[small])) small = p;
    if (small < 0) break;
    int target = -1;
    double longest = -1.0;
    for (const auto& [q, length] : boundary[small])
      if (length > longest) target = q, longest = length;
    area[target] += area[small];
    into[small] = target;
    for (const auto& [q, length] : boundary[small]) {
      boundary[q].erase(small);
      if (q == target) continue;
      boundary[target][q] += length;
      boundary[q][target] += length;
    }
    boundary[small].clear();
  }
  std::vector<int> number(regions, -1);
  int count = 0;
  for (int& p : region) {
    while (into[p] != p) p = into[p];
    if (number[p] < 0) number[p] = count++;
    p = number[p];
  }
  return count;
}

}  // namespace plush
