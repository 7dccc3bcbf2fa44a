#include "mesh/MeshTopology.h"

#include <algorithm>

namespace plush {

MeshTopology buildTopology(const TriMesh& mesh) {
  // Every vector is sized before it is filled, and edges are found without a
  // hash map: this runs a dozen times per pattern, and with growing vectors
  // and a hash map its time went mostly into allocations. The time is linear
  // whatever the vertex valence: the corner edges are bucketed by their
  // smaller end (a counting sort), and a vertex's bucket is matched against a
  // stamp per other end. Edges are numbered in order of first appearance
  // (face by face, corner by corner), as the stages downstream expect.
  MeshTopology topo;
  const int nv = mesh.numVertices();
  const int nf = mesh.numTriangles();
  const std::size_t corners = 3 * static_cast<std::size_t>(nf);
  auto ends = [&](std::size_t h) {  // the corner edge h = 3 f + k, smaller end first
    const auto& t = mesh.triangles[h / 3];
    const int a = t[h % 3], b = t[(h % 3 + 1) % 3];
    return a < b ? std::pair(a, b) : std::pair(b, a);
  };
  std::vector<int> valence(nv, 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) ++valence[v];
  topo.vertexFaces.resize(nv);
  for (int v = 0; v < nv; ++v) topo.vertexFaces[v].reserve(valence[v]);
  // bucket[first[a] ..) holds the corner edges whose smaller end is a, in order.
  std::vector<std::size_t> first(nv + 1, 0);
  for (std::size_t h = 0; h < corners; ++h) ++first[ends(h).first + 1];
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<int> bucket(corners);
  {
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    for (std::size_t h = 0; h < corners; ++h) bucket[next[ends(h).first]++] = static_cast<int>(h);
  }
  // earliest[h]: the first corner edge with the same two ends as h.
  std::vector<int> earliest(corners), stamp(nv, -1), seen(nv, 0);
  for (int a = 0; a < nv; ++a)
    for (std::size_t s = first[a]; s < first[a + 1]; ++s) {
      const int h = bucket[s];
      const int b = ends(h).second;
      if (stamp[b] != a) stamp[b] = a, seen[b] = h;
      earliest[h] = seen[b];
    }
  bucket = {};
  topo.faceEdges.resize(nf);
  topo.edges.reserve(corners / 2 + 1);
  topo.edgeFaces.reserve(corners / 2 + 1);
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k;
      int edge;
      if (earliest[h] == h) {
        edge = topo.numEdges();
        const auto [a, b] = ends(h);
        topo.edges.push_back({a, b});
        topo.edgeFaces.emplace_back().reserve(2);
      } else {
        edge = topo.faceEdges[earliest[h] / 3][earliest[h] % 3];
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
  std::vector<char> crossed(topo.numEdges(), 0);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < numFaces; ++seed) {
    if (comp[seed] >= 0) continue;
    comp[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      // Each edge is crossed once: an edge of k faces costs k, not k^2.
      for (int e : topo.faceEdges[f]) {
        if (crossed[e]) continue;
        crossed[e] = 1;
        for (int g : topo.edgeFaces[e])
          if (comp[g] < 0) {
            comp[g] = count;
            stack.push_back(g);
          }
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
