#include "flatten/Patch.h"

#include <unordered_map>

namespace plush {

int Patch::eulerCharacteristic() const {
  // Edge-manifold patch: each interior edge has two triangles, each boundary
  // edge one, so E = (3F + B) / 2 without building the topology.
  std::size_t boundaryEdges = 0;
  for (const auto& loop : boundary) boundaryEdges += loop.size();
  const int edges = static_cast<int>((3 * mesh.triangles.size() + boundaryEdges) / 2);
  return mesh.numVertices() - edges + mesh.numTriangles();
}

bool Patch::isDisk() const {
  return !pinched && boundary.size() == 1 && eulerCharacteristic() == 1;
}

void findBoundaryLoops(Patch& patch) {
  patch.boundary.clear();
  patch.pinched = false;
  // Boundary halfedges: those whose opposite halfedge is in no triangle of
  // the patch. Outgoing halfedges per vertex, in flat arrays (no hashing).
  const int n = patch.mesh.numVertices();
  std::vector<int> offset(n + 1, 0);
  for (const auto& t : patch.mesh.triangles)
    for (int k = 0; k < 3; ++k) ++offset[t[k] + 1];
  for (int v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<int> target(offset[n]);
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (const auto& t : patch.mesh.triangles)
    for (int k = 0; k < 3; ++k) target[fill[t[k]]++] = t[(k + 1) % 3];
  auto hasHalfedge = [&](int a, int b) {
    for (int i = offset[a]; i < offset[a + 1]; ++i)
      if (target[i] == b) return true;
    return false;
  };
  std::vector<int> next(n, -1);
  for (const auto& t : patch.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (hasHalfedge(b, a)) continue;
      if (next[a] >= 0) patch.pinched = true;  // two boundary halfedges leave a
      next[a] = b;
    }
  traceBoundaryLoops(patch, next);
}

void traceBoundaryLoops(Patch& patch, const std::vector<int>& next) {
  patch.boundary.clear();
  const int n = patch.mesh.numVertices();
  std::vector<char> visited(n, 0);
  for (int start = 0; start < n; ++start) {
    if (next[start] < 0 || visited[start]) continue;
    std::vector<int> loop;
    for (int v = start; v >= 0 && !visited[v]; v = next[v]) {
      visited[v] = 1;
      loop.push_back(v);
    }
    patch.boundary.push_back(std::move(loop));
  }
}

Patch extractPatch(const TriMesh& source, const std::vector<int>& faces) {
  Patch patch;
  std::unordered_map<int, int> local;
  local.reserve(faces.size() * 2);
  for (int f : faces) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const int g = source.triangles[f][k];
      auto [it, inserted] = local.emplace(g, patch.mesh.numVertices());
      if (inserted) {
        patch.mesh.positions.push_back(source.positions[g]);
        patch.globalVertex.push_back(g);
      }
      t[k] = it->second;
    }
    patch.mesh.triangles.push_back(t);
    patch.globalFace.push_back(f);
  }
  findBoundaryLoops(patch);
  return patch;
}

}  // namespace plush
