#include "mesh/MeshTopology.h"

#include <algorithm>

namespace plush {

MeshTopology buildTopology(const TriMesh& mesh) {
  // Every vector is sized before it is filled, and edges are found by
  // their smaller end instead of in a hash map: this runs a dozen times per
  // pattern, and with growing vectors and a hash map its time went mostly
  // into allocations.
  MeshTopology topo;
  const int nv = mesh.numVertices();
  const int nf = mesh.numTriangles();
  std::vector<int> corners(nv, 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) ++corners[v];
  topo.vertexFaces.resize(nv);
  for (int v = 0; v < nv; ++v) topo.vertexFaces[v].reserve(corners[v]);
  // The edges whose smaller end is v, as (other end, edge), in slots
  // [first[v], first[v] + used[v]); a vertex is in at most 2 edges per corner.
  std::vector<int> first(nv + 1, 0), used(nv, 0);
  for (int v = 0; v < nv; ++v) first[v + 1] = first[v] + 2 * corners[v];
  std::vector<std::pair<int, int>> slot(first[nv]);
  topo.faceEdges.resize(nf);
  topo.edges.reserve(static_cast<std::size_t>(nf) * 3 / 2 + 1);
  topo.edgeFaces.reserve(static_cast<std::size_t>(nf) * 3 / 2 + 1);
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      int edge = -1;
      for (int s = first[a]; s < first[a] + used[a] && edge < 0; ++s)
        if (slot[s].first == b) edge = slot[s].second;
      if (edge < 0) {
        edge = topo.numEdges();
        slot[first[a] + used[a]++] = {b, edge};
        topo.edges.push_back({a, b});
        topo.edgeFaces.emplace_back().reserve(2);
      }
      topo.edgeFaces[edge].push_back(f);
      topo.faceEdges[f][k] = edge;
      topo.vertexFaces[t[k]].push_back(f);
    }
  }
  topo.faceAcross.resize(nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::vector<int>& faces = topo.edgeFaces[topo.faceEdges[f][k]];
      topo.faceAcross[f][k] = faces.size() != 2 ? -1 : faces[0] == f ? faces[1] : faces[0];
    }
  std::vector<int> degree(nv, 0);
  for (const auto& e : topo.edges)
    if (e[0] != e[1]) ++degree[e[0]], ++degree[e[1]];
  topo.vertexNeighbours.resize(nv);
  topo.vertexEdges.resize(nv);
  for (int v = 0; v < nv; ++v) {
    topo.vertexNeighbours[v].reserve(degree[v]);
    topo.vertexEdges[v].reserve(degree[v]);
  }
  for (int i = 0; i < topo.numEdges(); ++i) {
    const auto& e = topo.edges[i];
    if (e[0] == e[1]) continue;
    topo.vertexNeighbours[e[0]].push_back(e[1]);
    topo.vertexNeighbours[e[1]].push_back(e[0]);
    topo.vertexEdges[e[0]].push_back(i);
    topo.vertexEdges[e[1]].push_back(i);
  }
  for (auto& n : topo.vertexNeighbours) std::sort(n.begin(), n.end());
  return topo;
}

std::vector<int> ringNeighbourhood(const MeshTopology& topo, int v, int rings,
                                   std::vector<int>& mark) {
  // `mark` holds the visiting vertex + 1 so it never needs clearing between calls.
  if (mark.size() != topo.vertexNeighbours.size()) mark.assign(topo.vertexNeighbours.size(), 0);
  std::vector<int> result;
  std::vector<int> frontier{v};
  mark[v] = v + 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int u : frontier)
      for (int w : topo.vertexNeighbours[u])
        if (mark[w] != v + 1) {
          mark[w] = v + 1;
          next.push_back(w);
          result.push_back(w);
        }
    frontier.swap(next);
  }
  return result;
}

int faceComponents(const MeshTopology& topo, int numFaces, std::vector<int>& comp) {
  comp.assign(numFaces, -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < numFaces; ++seed) {
    if (comp[seed] >= 0) continue;
    comp[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e : topo.faceEdges[f])
        for (int g : topo.edgeFaces[e])
          if (comp[g] < 0) {
            comp[g] = count;
            stack.push_back(g);
          }
    }
    ++count;
  }
  return count;
}

std::vector<double> edgeLengths(const TriMesh& mesh, const MeshTopology& topo) {
  std::vector<double> lengths(topo.numEdges());
  for (int e = 0; e < topo.numEdges(); ++e)
    lengths[e] = (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm();
  return lengths;
}

int edgeBetween(const MeshTopology& topo, int a, int b) {
  for (int e : topo.vertexEdges[a])
    if (topo.edges[e][0] == b || topo.edges[e][1] == b) return e;
  return -1;
}

}  // namespace plush
