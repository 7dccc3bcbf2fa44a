#include "seams/ClosedSlit.h"

#include "seams/SeamRemoval.h"

#include <limits>

namespace plush {

bool sewUpClosedSlit(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                     const OutlineCrossing& crossing, double maxAreaChange, std::uint8_t keptKinds,
                     std::vector<std::uint8_t>& kinds) {
  const Patch& patch = crossing.patch;
  const std::vector<int>& loop = patch.boundary[0];
  const int n = static_cast<int>(loop.size());
  auto edgeAt = [&](int k) {
    k = ((k % n) + n) % n;
    return edgeBetween(topo, patch.globalVertex[loop[k]], patch.globalVertex[loop[(k + 1) % n]]);
  };
  // Sides lying over each other touch at their corners too, so the edges
  // found may be a neighbour off the two sides of one seam edge.
  int i = -1, j = -1;
  for (int a = -1; a <= 1 && i < 0; ++a)
    for (int b = -1; b <= 1 && i < 0; ++b)
      if (edgeAt(crossing.first + a) >= 0 && edgeAt(crossing.first + a) == edgeAt(crossing.second + b))
        i = crossing.first + a, j = crossing.second + b;
  if (i < 0) return false;
  // The sides run from the mouth to the tip on one and back on the other:
  // edges i + k and j - k are one seam edge, out to where they part.
  std::vector<int> slit;
  for (int k = 0; k < n / 2 && edgeAt(i + k) == edgeAt(j - k); ++k) slit.push_back(edgeAt(i + k));
  for (int k = 1; k < n / 2 && edgeAt(i - k) == edgeAt(j + k); ++k) slit.push_back(edgeAt(i - k));
  std::vector<std::uint8_t> sewn = kinds;
  for (int e : slit) {
    if (kinds[e] & keptKinds) return false;
    sewn[e] = 0;
  }
  const PieceVerdict sewnUp =
      checkPiece(mesh, topo, faces, sewn, maxAreaChange, std::numeric_limits<double>::infinity());
  if (!sewnUp.ok && !sewnUp.outlineCrosses) return false;
  kinds = std::move(sewn);
  return true;
}

}  // namespace plush
