#include "seams/BayCut.h"

#include "flatten/OverlapCheck.h"
#include "seams/Pieces.h"
#include "seams/ShortestPaths.h"

#include <algorithm>
#include <cmath>

namespace plush {

std::vector<int> bayCut(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                        const std::vector<int>& faces, const std::vector<std::uint8_t>& kinds,
                        const std::vector<Eigen::Vector2d>& outline) {
  const Patch patch = cutPiece(mesh, topo, faces, kinds);
  if (!patch.isDisk() || patch.boundary[0].size() != outline.size()) return {};
  const std::vector<int>& loop = patch.boundary[0];
  const int n = static_cast<int>(loop.size());
  const auto crossing = firstSelfCrossing(outline);
  if (!crossing) return {};
  const int i = std::min(crossing->first, crossing->second), j = std::max(crossing->first, crossing->second);
  // The crossing parts the outline into two loops; at a bay one of them,
  // the bay's, turns against the piece.
  std::vector<int> bay, rest;  // outline positions
  std::vector<Eigen::Vector2d> bayLoop, restLoop;
  for (int k = i + 1; k <= j; ++k) bay.push_back(k), bayLoop.push_back(outline[k]);
  for (int k = j + 1; k < i + 1 + n; ++k) rest.push_back(k % n), restLoop.push_back(outline[k % n]);
  if (bay.size() < 2 || rest.size() < 4) return {};
  const bool ccw = signedArea(outline) > 0;
  if ((signedArea(bayLoop) > 0) == ccw) std::swap(bay, rest), std::swap(bayLoop, restLoop);
  if ((signedArea(bayLoop) > 0) == ccw || rest.size() < 4) return {};
  auto global = [&](int k) { return patch.globalVertex[loop[k]]; };
  auto arcLengths = [&](const std::vector<int>& arc) {
    std::vector<double> s(arc.size(), 0.0);
    for (std::size_t k = 1; k < arc.size(); ++k)
      s[k] = s[k - 1] + (mesh.positions[global(arc[k])] - mesh.positions[global(arc[k - 1])]).norm();
    return s;
  };
  const std::vector<double> bayS = arcLengths(bay), restS = arcLengths(rest);
  std::size_t apex = 0;
  for (std::size_t k = 0; k < bay.size(); ++k)
    if (std::abs(bayS[k] - bayS.back() / 2) < std::abs(bayS[apex] - bayS.back() / 2)) apex = k;
  // The middle half of the rest, so that the cut parts the bay's two sides
  // instead of slicing along one of them.
  std::vector<int> targets;
  for (std::size_t k = 0; k < rest.size(); ++k)
    if (restS[k] >= restS.back() / 4 && restS[k] <= 3 * restS.back() / 4) targets.push_back(global(rest[k]));
  // Through the piece's inside: its interior vertices and its edges without seams.
  std::vector<char> allowed(mesh.numVertices(), 0);
  for (int g : patch.globalVertex) allowed[g] = 1;
  for (int b : loop) allowed[patch.globalVertex[b]] = 0;
  allowed[global(bay[apex])] = 1;
  for (int t : targets) allowed[t] = 1;
  return shortestPathBetweenSets(topo, w, {global(bay[apex])}, targets, allowed,
                                 edgesOffPiece(topo, mesh.numTriangles(), faces, kinds));
}

}  // namespace plush
