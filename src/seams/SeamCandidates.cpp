#include "seams/SeamCandidates.h"

#include "seams/ShortestPaths.h"

namespace plush {

std::vector<int> boundaryEdgesBetween(const MeshTopology& topo, const std::vector<int>& value) {
  std::vector<int> edges;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() == 2 && value[faces[0]] != value[faces[1]]) edges.push_back(e);
  }
  return edges;
}

SeamCandidateSet buildSeamCandidates(const SeamCandidateInput& in) {
  const MeshTopology& topo = *in.topo;
  SeamCandidateSet out;
  out.edgeKinds.assign(topo.numEdges(), 0);
  for (const auto& path : allPairsShortestPaths(topo, in.w, in.extremePoints, in.threads)) {
    if (path.empty()) continue;
    ++out.structuralPaths;
    for (int e : path) out.edgeKinds[e] |= kStructural;
  }
  if (!in.facePart.empty())
    for (int e : boundaryEdgesBetween(topo, in.facePart)) out.edgeKinds[e] |= kSegmentation;
  const auto& labels = in.mesh->faceLabel;
  if (labels.size() == static_cast<std::size_t>(in.mesh->numTriangles()))
    for (int e : boundaryEdgesBetween(topo, labels)) out.edgeKinds[e] |= kTexture;
  return out;
}

}  // namespace plush
