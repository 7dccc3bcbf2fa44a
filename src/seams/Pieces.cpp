#include "seams/Pieces.h"

#include "mesh/UnionFind.h"

#include <unordered_map>

namespace plush {
PieceSet findPieces(const MeshTopology& topo, int numFaces, const std::vector<std::uint8_t>& seam) {
  UnionFind uf(numFaces);
  for (int e = 0; e < topo.numEdges(); ++e)
    if (!seam[e] && topo.edgeFaces[e].size() == 2) uf.unite(topo.edgeFaces[e][0], topo.edgeFaces[e][1]);
  PieceSet set;
  set.facePiece.assign(numFaces, -1);
  std::unordered_map<int, int> pieceOfRoot;
  for (int f = 0; f < numFaces; ++f) {
    auto [it, inserted] = pieceOfRoot.emplace(uf.find(f), set.count());
    if (inserted) set.faces.emplace_back();
    set.facePiece[f] = it->second;
    set.faces[it->second].push_back(f);
  }
  return set;
}

Patch cutPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
               const std::vector<std::uint8_t>& seam) {
  const int nf = static_cast<int>(faces.size());
  std::unordered_map<int, int> localFace;
  localFace.reserve(nf * 2);
  for (int i = 0; i < nf; ++i) localFace[faces[i]] = i;
  // Corners (local face, k) are one vertex when joined across non-seam edges.
  UnionFind corners(3 * nf);
  auto cornerOf = [&](int local, int v) {
    const auto& t = mesh.triangles[faces[local]];
    return 3 * local + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
  };
  for (int i = 0; i < nf; ++i)
    for (int e : topo.faceEdges[faces[i]]) {
      if (seam[e] || topo.edgeFaces[e].size() != 2) continue;
      const int g = topo.edgeFaces[e][0] == faces[i] ? topo.edgeFaces[e][1] : topo.edgeFaces[e][0];
      auto it = localFace.find(g);
      if (it == localFace.end() || it->second < i) continue;
      for (int v : topo.edges[e]) corners.unite(cornerOf(i, v), cornerOf(it->second, v));
    }
  Patch patch;
  std::unordered_map<int, int> vertexOfRoot;
  for (int i = 0; i < nf; ++i) {
    const auto& t = mesh.triangles[faces[i]];
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = vertexOfRoot.emplace(corners.find(3 * i + k), patch.mesh.numVertices());
      if (inserted) {
        patch.mesh.positions.push_back(mesh.positions[t[k]]);
        patch.globalVertex.push_back(t[k]);
      }
      local[k] = it->second;
    }
    patch.mesh.triangles.push_back(local);
    patch.globalFace.push_back(faces[i]);
  }
  findBoundaryLoops(patch);
  return patch;
}

}  // namespace plush
