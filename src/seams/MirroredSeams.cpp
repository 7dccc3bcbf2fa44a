#include "seams/MirroredSeams.h"

#include <cmath>

namespace plush {
namespace {

// A vertex shared by the halves lies on the plane to this share of the
// mesh's size (unit diagonal): refinement keeps it there to rounding.
constexpr double kOnPlane = 1e-9;

bool inHalf(const TriMesh& mesh, const MirrorSymmetry& symmetry, int t) {
  return symmetry.inHalf(mesh.sourceFace.empty() ? t : mesh.sourceFace[t]);
}

}  // namespace

std::vector<int> edgesBetweenHalves(const TriMesh& mesh, const MeshTopology& topo, const MirrorSymmetry& symmetry) {
  std::vector<int> out;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() == 2 && inHalf(mesh, symmetry, faces[0]) != inHalf(mesh, symmetry, faces[1])) out.push_back(e);
  }
  return out;
}

std::optional<MirroredSeamMesh> mirrorSeams(const SmoothedSeamMesh& seams, const MirrorSymmetry& symmetry,
                                            std::string* whyNot) {
  auto refuse = [&](const std::string& why) -> std::optional<MirroredSeamMesh> {
    if (whyNot) *whyNot = why;
    return std::nullopt;
  };
  const TriMesh& mesh = seams.mesh;
  const int n = mesh.numVertices();
  // Vertices of the half, and those it shares with the other (on the plane).
  std::vector<char> front(n, 0), behind(n, 0);
  std::vector<int> half;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const bool mine = inHalf(mesh, symmetry, t);
    if (mine) half.push_back(t);
    for (int v : mesh.triangles[t]) (mine ? front : behind)[v] = 1;
  }
  if (half.empty()) return refuse("no triangle lies in the half in front of the mirror plane");

  MirroredSeamMesh out;
  TriMesh& m = out.seams.mesh;
  std::vector<int> number(n, -1), original;  // original: the seams' vertex of each of the half's
  for (int v = 0; v < n; ++v) {
    if (!front[v]) continue;
    if (behind[v] && std::abs(symmetry.plane.signedDistance(mesh.positions[v])) > kOnPlane)
      return refuse("a seam crosses the mirror plane at vertex " + std::to_string(v));
    number[v] = static_cast<int>(original.size());
    original.push_back(v);
  }
  const int kept = static_cast<int>(original.size());
  auto sourceVertex = [&](int v) { return mesh.sourceVertex.empty() ? v : mesh.sourceVertex[v]; };
  out.mirrorVertex.assign(kept, -1);
  for (int i = 0; i < kept; ++i) {
    const int v = original[i];
    m.positions.push_back(mesh.positions[v]);
    m.sourceVertex.push_back(sourceVertex(v));
  }
  for (int i = 0; i < kept; ++i) {
    const int v = original[i];
    if (behind[v]) {
      out.mirrorVertex[i] = i;
      continue;
    }
    out.mirrorVertex[i] = static_cast<int>(m.positions.size());
    out.mirrorVertex.push_back(i);
    m.positions.push_back(symmetry.plane.mirrored(mesh.positions[v]));
    m.sourceVertex.push_back(symmetry.mirrorVertex(sourceVertex(v)));
  }
  out.halfTriangles = static_cast<int>(half.size());
  for (int pass = 0; pass < 2; ++pass)
    for (int t : half) {
      const auto& tri = mesh.triangles[t];
      const int face = mesh.sourceFace.empty() ? t : mesh.sourceFace[t];
      std::array<int, 3> corners{number[tri[0]], number[tri[1]], number[tri[2]]};
      if (pass == 1) corners = {out.mirrorVertex[corners[0]], out.mirrorVertex[corners[2]], out.mirrorVertex[corners[1]]};
      m.triangles.push_back(corners);
      m.sourceFace.push_back(pass == 0 ? face : symmetry.mirrorFace(face));
      m.faceLabel.push_back(mesh.faceLabel.empty() ? 0 : mesh.faceLabel[t]);
    }
  out.seams.topo = buildTopology(m);
  const MeshTopology& topo = out.seams.topo;
  for (int e = 0; e < topo.numEdges(); ++e)
    if (topo.edgeFaces[e].size() != 2)
      return refuse("the mirrored halves do not close at an edge (" + std::to_string(topo.edgeFaces[e].size()) +
                    " faces): a seam runs between two points of the mirror plane");

  // Kinds and W: an edge of the half keeps its own, its image takes them.
  out.seams.kinds.assign(topo.numEdges(), 0);
  out.seams.w.assign(topo.numEdges(), 0.0);
  out.mirrorEdge.assign(topo.numEdges(), -1);
  for (int e = 0; e < topo.numEdges(); ++e) {
    const int a = topo.edges[e][0], b = topo.edges[e][1];
    const int image = edgeBetween(topo, out.mirrorVertex[a], out.mirrorVertex[b]);
    if (image < 0) return refuse("an edge of the mirrored seams has no image");
    out.mirrorEdge[e] = image;
    if (a >= kept || b >= kept) continue;  // an image: set from its edge below
    const int source = edgeBetween(seams.topo, original[a], original[b]);
    if (source < 0) return refuse("an edge of the half is not an edge of the seams' mesh");
    for (int target : {e, image}) {
      out.seams.kinds[target] |= seams.kinds[source];
      out.seams.w[target] = seams.w[source];
    }
  }
  out.seams.segments = seams.segments;
  out.seams.straightened = seams.straightened;
  out.seams.structureLines = seams.structureLines;
  out.seams.lengthOnEdges = seams.lengthOnEdges;
  out.seams.lengthTaut = seams.lengthTaut;
  out.seams.lengthShipped = seams.lengthShipped;
  return out;
}

}  // namespace plush
