#include "pattern/MergeNarrowPieces.h"

#include "pattern/PieceShape.h"
#include "pattern/SeamAllowance.h"
#include "seams/SeamGraph.h"

#include <algorithm>
#include <map>

namespace plush {

std::vector<int> narrowPieceIndices(const Pattern& pattern, double leastWidth) {
  std::vector<int> out;
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p)
    if (offsetOutline(outlinePoints(pattern.pieces[p]), -0.5 * leastWidth).empty()) out.push_back(static_cast<int>(p));
  return out;
}

std::optional<NarrowJoin> mergeNarrowPiece(const std::vector<int>& narrow, const PieceSet& pieces, const TriMesh& mesh,
                                           const MeshTopology& topo, const std::vector<char>& fixed,
                                           const std::vector<char>& skipped, const std::set<NarrowJoin>& refused,
                                           std::vector<std::uint8_t>& kinds) {
  auto removable = [&](int e) { return kinds[e] && !(kinds[e] & kTexture) && (fixed.empty() || !fixed[e]); };
  for (int p : narrow) {
    if (p >= pieces.count() || skipped[pieces.faces[p].front()]) continue;
    // The seam shared with each neighbour, by length.
    std::map<int, double> shared;
    for (int f : pieces.faces[p])
      for (int k = 0; k < 3; ++k) {
        const int e = topo.faceEdges[f][k], g = topo.faceAcross[f][k];
        if (g < 0 || !removable(e) || pieces.facePiece[g] == p) continue;
        shared[pieces.facePiece[g]] += (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm();
      }
    std::vector<std::pair<double, int>> byLength;
    for (const auto& [q, length] : shared) byLength.push_back({-length, q});
    std::sort(byLength.begin(), byLength.end());
    // Joined along two runs, a piece would close around another (a ring).
    for (const auto& [length, q] : byLength) {
      const NarrowJoin join{pieces.faces[p].front(), pieces.faces[q].front()};
      if (refused.count(join)) continue;
      std::vector<std::uint8_t> joined = kinds;
      for (int f : pieces.faces[p])
        for (int k = 0; k < 3; ++k) {
          const int e = topo.faceEdges[f][k], g = topo.faceAcross[f][k];
          if (g >= 0 && pieces.facePiece[g] == q && removable(e)) joined[e] = 0;
        }
      std::vector<int> faces = pieces.faces[p];
      faces.insert(faces.end(), pieces.faces[q].begin(), pieces.faces[q].end());
      std::sort(faces.begin(), faces.end());
      if (!cutPiece(mesh, topo, faces, joined).isDisk()) continue;
      kinds = std::move(joined);
      return join;
    }
  }
  return std::nullopt;
}

}  // namespace plush
