#include "pattern/MergeNarrowPieces.h"

#include "pattern/PieceShape.h"
#include "pattern/SeamAllowance.h"
#include "seams/SeamGraph.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace plush {

std::vector<int> narrowPieceIndices(const Pattern& pattern, double leastWidth) {
  std::vector<int> out;
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p)
    if (offsetOutline(outlinePoints(pattern.pieces[p]), -0.5 * leastWidth).empty()) out.push_back(static_cast<int>(p));
  return out;
}

namespace {

double pieceArea2d(const PatternPiece& piece) {
  double area = 0.0;
  for (const auto& t : piece.triangles) {
    const Eigen::Vector2d u = piece.vertices2d[t[1]] - piece.vertices2d[t[0]];
    const Eigen::Vector2d v = piece.vertices2d[t[2]] - piece.vertices2d[t[0]];
    area += 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
  }
  return area;
}

double outlineLength(const PatternPiece& piece) {
  double length = 0.0;
  for (std::size_t k = 0; k < piece.outline.size(); ++k)
    length += (piece.vertices2d[piece.outline[(k + 1) % piece.outline.size()]] - piece.vertices2d[piece.outline[k]]).norm();
  return length;
}

}  // namespace

std::vector<int> speckPieceIndices(const Pattern& pattern) {
  std::vector<double> areas;
  double total = 0.0;
  for (const PatternPiece& piece : pattern.pieces) total += areas.emplace_back(pieceArea2d(piece));
  std::vector<int> out;
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p) {
    const double perimeter = outlineLength(pattern.pieces[p]);
    const double width = perimeter > 0 ? 2 * areas[p] / perimeter : 0.0;
    if (areas[p] < kSpeckAreaShare * total || width < kSpeckWidthShare * std::sqrt(total))
      out.push_back(static_cast<int>(p));
  }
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
