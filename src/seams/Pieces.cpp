#include "seams/Pieces.h"

#include "flatten/OverlapCheck.h"
#include "mesh/UnionFind.h"

#include <algorithm>
#include <numeric>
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
  // Local index of a mesh face: a per-thread scratch array, cleared after
  // (this runs for every piece the greedy removal tries, on every thread).
  thread_local std::vector<int> localOf;
  if (localOf.size() < static_cast<std::size_t>(mesh.numTriangles())) localOf.assign(mesh.numTriangles(), -1);
  for (int i = 0; i < nf; ++i) localOf[faces[i]] = i;
  auto localFace = [&](int g) { return localOf[g]; };
  // Corners (local face, k) are one vertex when joined across non-seam edges.
  UnionFind corners(3 * nf);
  auto cornerOf = [&](int local, int v) {
    const auto& t = mesh.triangles[faces[local]];
    return 3 * local + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
  };
  for (int i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) {
      const int e = topo.faceEdges[faces[i]][k];
      const int g = topo.faceAcross[faces[i]][k];
      if (seam[e] || g < 0) continue;
      const int j = localFace(g);
      if (j < i) continue;
      for (int v : topo.edges[e]) corners.unite(cornerOf(i, v), cornerOf(j, v));
    }
  Patch patch;
  std::vector<int> vertexOfRoot(3 * nf, -1);
  for (int i = 0; i < nf; ++i) {
    const auto& t = mesh.triangles[faces[i]];
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      int& vertex = vertexOfRoot[corners.find(3 * i + k)];
      if (vertex < 0) {
        vertex = patch.mesh.numVertices();
        patch.mesh.positions.push_back(mesh.positions[t[k]]);
        patch.globalVertex.push_back(t[k]);
      }
      local[k] = vertex;
    }
    patch.mesh.triangles.push_back(local);
    patch.globalFace.push_back(faces[i]);
  }
  // The boundary halfedges, as findBoundaryLoops would find them: a face's
  // halfedge a -> b is inner when the face across its mesh edge is in the
  // piece and runs b -> a there. Only an edge with more than two faces
  // needs findBoundaryLoops' search.
  const int n = patch.mesh.numVertices();
  std::vector<int> next(n, -1);
  bool generic = false;
  for (int i = 0; i < nf && !generic; ++i)
    for (int k = 0; k < 3; ++k) {
      const auto& t = patch.mesh.triangles[i];
      const int a = t[k], b = t[(k + 1) % 3];
      const int g = topo.faceAcross[faces[i]][k];
      if (g < 0 && topo.edgeFaces[topo.faceEdges[faces[i]][k]].size() > 2) {
        generic = true;
        break;
      }
      const int j = g < 0 ? -1 : localOf[g];
      bool inner = false;
      if (j >= 0) {
        const auto& u = patch.mesh.triangles[j];
        for (int kk = 0; kk < 3; ++kk) inner |= u[kk] == b && u[(kk + 1) % 3] == a;
      }
      if (inner) continue;
      if (next[a] >= 0) patch.pinched = true;  // two boundary halfedges leave a
      next[a] = b;
    }
  for (int f : faces) localOf[f] = -1;
  if (generic) {
    findBoundaryLoops(patch);
  } else {
    traceBoundaryLoops(patch, next);
  }
  return patch;
}

std::vector<std::vector<int>> splitPiece(const MeshTopology& topo, int numFaces, const std::vector<int>& faces,
                                         const std::vector<std::uint8_t>& seam) {
  constexpr int kOutside = -2, kUnseen = -1;
  std::vector<int> group(numFaces, kOutside);
  for (int f : faces) group[f] = kUnseen;
  std::vector<int> seeds = faces;
  std::sort(seeds.begin(), seeds.end());
  std::vector<std::vector<int>> groups;
  for (int seed : seeds) {
    if (group[seed] != kUnseen) continue;
    const int id = static_cast<int>(groups.size());
    groups.emplace_back();
    std::vector<int> stack{seed};
    group[seed] = id;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      groups[id].push_back(f);
      for (int e : topo.faceEdges[f]) {
        if (seam[e]) continue;
        for (int g : topo.edgeFaces[e])
          if (group[g] == kUnseen) group[g] = id, stack.push_back(g);
      }
    }
    std::sort(groups[id].begin(), groups[id].end());
  }
  return groups;
}

std::vector<std::uint8_t> edgesOffPiece(const MeshTopology& topo, int numFaces, const std::vector<int>& faces,
                                        const std::vector<std::uint8_t>& seam) {
  std::vector<char> inPiece(numFaces, 0);
  for (int f : faces) inPiece[f] = 1;
  std::vector<std::uint8_t> off(topo.numEdges(), 1);
  for (int f : faces)
    for (int e : topo.faceEdges[f]) {
      bool inside = !seam[e];
      for (int g : topo.edgeFaces[e]) inside &= inPiece[g] != 0;
      off[e] = inside ? 0 : 1;
    }
  return off;
}

std::optional<OutlineCrossing> findOutlineCrossing(const TriMesh& mesh, const MeshTopology& topo,
                                                   const std::vector<int>& faces,
                                                   const std::vector<std::uint8_t>& seam,
                                                   const std::vector<Eigen::Vector2d>& outline) {
  const auto crossing = firstSelfCrossing(outline);
  if (!crossing) return std::nullopt;
  OutlineCrossing out;
  out.patch = cutPiece(mesh, topo, faces, seam);
  if (out.patch.boundary.size() != 1 || out.patch.boundary[0].size() != outline.size()) return std::nullopt;
  out.first = crossing->first;
  out.second = crossing->second;
  return out;
}

}  // namespace plush
