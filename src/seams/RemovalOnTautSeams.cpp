#include "seams/RemovalOnTautSeams.h"

namespace plush {

TautSeamRemoval removeAgainOnTautSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<std::uint8_t>& kept, const SmoothedSeamMesh& shipped,
                                     const std::vector<int>& nodes, const SeamRemovalOptions& removal,
                                     const SmoothSeamsOptions& smoothing) {
  TautSeamRemoval out;
  out.lengthFirst = shipped.lengthShipped;
  if (shipped.lengthShipped <= kSecondRemovalOverTaut * shipped.lengthTaut ||
      mesh.numTriangles() > kSecondRemovalUpToTriangles)
    return out;
  out.tried = true;
  // The first removal's seams pulled taut, every one, on the mesh refined along them.
  SmoothSeamsOptions unchecked = smoothing;
  unchecked.verifyPieces = false;
  const SmoothedSeamMesh taut = smoothSeams(mesh, topo, kept, w, nodes, unchecked);
  std::vector<std::uint8_t> kinds = taut.kinds;
  SeamRemovalOptions again = removal;
  again.moveSeams = false;
  out.stats = removeSeamsGreedily(taut.mesh, taut.topo, taut.w, nodes, kinds, again);
  // The edges kept on their edges, on the refined mesh (which keeps the
  // vertices' numbers).
  SmoothSeamsOptions onTaut = smoothing;
  onTaut.keptOnEdges.clear();
  for (int e : smoothing.keptOnEdges) {
    const int g = edgeBetween(taut.topo, topo.edges[e][0], topo.edges[e][1]);
    if (g >= 0) onTaut.keptOnEdges.push_back(g);
  }
  out.seams = smoothSeams(taut.mesh, taut.topo, kinds, taut.w, nodes, onTaut);
  out.lengthSecond = out.seams.lengthShipped;
  out.taken = out.lengthSecond < out.lengthFirst;
  return out;
}

}  // namespace plush
