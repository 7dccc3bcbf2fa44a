// Symmetric surface: a nearly mirror-symmetric model made exactly so, by
// keeping the half in front of its mirror plane and mirroring it onto the
// other side. On it every seam can have its mirror seam and every piece its
// mirror twin, which a designer cuts as a pair from one drawing.
#pragma once

#include "fields/MirrorPlane.h"
#include "mesh/TriMesh.h"

#include <optional>
#include <string>
#include <vector>

namespace plush {

/// How a symmetric surface numbers its vertices and faces, so that the
/// mirror image of each is known: the half's own vertices (0..halfVertices-1),
/// the vertices on the plane (their own images), the half's vertices
/// mirrored (in the same order); the half's faces, then theirs mirrored.
struct MirrorSymmetry {
  MirrorPlane plane;
  int halfVertices = 0, planeVertices = 0, halfFaces = 0;

  int mirrorVertex(int v) const {
    if (v < 0) return v;
    if (v < halfVertices) return v + halfVertices + planeVertices;
    if (v < halfVertices + planeVertices) return v;
    return v - halfVertices - planeVertices;
  }
  int mirrorFace(int f) const { return f < halfFaces ? f + halfFaces : f - halfFaces; }
  bool inHalf(int face) const { return face < halfFaces; }
};

struct SymmetricSurface {
  TriMesh mesh;                            // triangles; sourceFace: the polygon, sourceVertex: the vertex itself
  std::vector<std::vector<int>> polygons;  // the faces (a triangle, or a quad cut by the plane), counter-clockwise
  MirrorSymmetry symmetry;
  double largestMoved = 0.0;               // the farthest a vertex was moved onto the plane, in mesh units
};

/// `mesh`: closed, oriented; `plane` its mirror plane. The half on the
/// normal's side is kept: its triangles cut where they cross the plane
/// (vertices within a tenth of their shortest edge of it moved onto it, so
/// that the cut leaves no sliver), then mirrored and joined along the
/// plane. A face of the half keeps its label (faceLabel); an image takes
/// that of the face behind the plane nearest it. None, with `whyNot`
/// said, when the result would not be a closed manifold (the surface lies
/// in the plane somewhere, or touches itself on it).
std::optional<SymmetricSurface> symmetricSurface(const TriMesh& mesh, const MirrorPlane& plane,
                                                 std::string* whyNot = nullptr);

}  // namespace plush
