#include "parts/Componentize.h"

#include "mesh/MeshRepair.h"
#include "mesh/MeshTopology.h"
#include "seams/Pieces.h"

#include <cstdint>

#include <algorithm>
#include <map>

namespace plush {
namespace {

// The faces `faces` of `mesh` as a mesh of their own. A vertex where the
// piece's border passes twice (two fans of faces around it that do not share
// an edge) gets one copy per fan, so the border loops are simple.
TriMesh extract(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces) {
  std::vector<char> in(mesh.numTriangles(), 0);
  for (int f : faces) in[f] = 1;
  TriMesh out;
  std::map<std::pair<int, int>, int> copy;  // (mesh vertex, fan) -> vertex of out
  // The fan of face f around vertex v: faces of the piece reached from f by
  // turning about v across shared edges of the piece.
  auto fanOf = [&](int v, int f) {
    int smallest = f;
    std::vector<int> stack{f}, seen{f};
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      for (int e : topo.faceEdges[g]) {
        if (topo.edges[e][0] != v && topo.edges[e][1] != v) continue;
        for (int h : topo.edgeFaces[e])
          if (in[h] && std::find(seen.begin(), seen.end(), h) == seen.end()) {
            seen.push_back(h);
            stack.push_back(h);
            smallest = std::min(smallest, h);
          }
      }
    }
    return smallest;
  };
  for (int f : faces) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      const auto key = std::make_pair(v, fanOf(v, f));
      auto it = copy.find(key);
      if (it == copy.end()) {
        it = copy.emplace(key, out.numVertices()).first;
        out.positions.push_back(mesh.positions[v]);
        out.sourceVertex.push_back(v);
      }
      t[k] = it->second;
    }
    out.triangles.push_back(t);
    out.sourceFace.push_back(f);
    out.faceLabel.push_back(0);
  }
  return out;
}

}  // namespace

std::vector<PartComponent> componentize(const TriMesh& mesh, const std::vector<int>& facePart) {
  const MeshTopology topo = buildTopology(mesh);
  // Connected pieces of each label: the face components across edges whose
  // two faces have the same label.
  std::vector<std::uint8_t> between(topo.numEdges(), 0);
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    between[e] = faces.size() == 2 && facePart[faces[0]] != facePart[faces[1]];
  }
  std::vector<std::vector<int>> pieces = findPieces(topo, mesh.numTriangles(), between).faces;
  std::stable_sort(pieces.begin(), pieces.end(),
                   [&](const auto& a, const auto& b) { return facePart[a.front()] < facePart[b.front()]; });
  std::vector<PartComponent> out;
  for (const auto& faces : pieces) {
    PartComponent c;
    c.part = facePart[faces.front()];
    c.mesh = extract(mesh, topo, faces);
    c.partFaces = c.mesh.numTriangles();
    const HoleFillResult filled = fillHoles(c.mesh);
    c.holes = filled.holes;
    c.faired = filled.faired;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace plush
