// RefineAlongCurves: splits a mesh along curves that run straight across its
// faces, so that every curve becomes a path of edges of the refined mesh.
//
// A curve is a chain of surface points (mesh vertices or points on edges);
// consecutive points lie in one face and are joined by a straight chord in it.
// Refinement splits every edge at the points the curves cross it and cuts
// every face along its chords into convex cells, each triangulated without
// degenerate triangles. Old vertices keep their indices and positions.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"

#include <array>
#include <utility>
#include <vector>

namespace plush {

/// A mesh vertex (vertex >= 0), or the point on topology edge `edge` at
/// parameter t (0 < t < 1) from edges[edge][0] to edges[edge][1].
struct SurfaceCurvePoint {
  int vertex = -1;
  int edge = -1;
  double t = 0.0;

  bool isVertex() const { return vertex >= 0; }
};

struct SurfaceCurve {
  std::vector<SurfaceCurvePoint> points;  // first == last vertex for a closed curve
  // faces[k]: the face holding the chord points[k] -> points[k + 1]; -1 when
  // both are vertices (the chord is then the mesh edge between them).
  std::vector<int> faces;
};

struct RefinedMesh {
  // faceLabel and sourceFace of the parent (0 and the parent's index where the
  // input has none); sourceVertex: the input's (identity where it has none), -1 for new vertices.
  TriMesh mesh;
  std::vector<int> parentTriangle;                // per refined triangle
  std::vector<std::array<int, 2>> newVertexEdge;  // per new vertex V + i: the input edge (a < b) it lies on
  std::vector<double> newVertexT;                 // its parameter from newVertexEdge[i][0]
  std::vector<std::vector<int>> curveVertices;    // per curve: its vertex path in the refined mesh
};

/// Pairs of curves (i <= j; i == j: the curve alone is invalid) that may not
/// be refined together: they share a vertex that is not an end of both, cross
/// an edge at the same point, one crosses an edge the other runs along, or
/// their chords cross inside a face. A curve is invalid on its own when it
/// visits a vertex or edge point twice, or a chord is degenerate (runs along
/// a side of its face or leaves its face). Sorted, without repeats.
std::vector<std::pair<int, int>> findCurveConflicts(const TriMesh& mesh, const MeshTopology& topo,
                                                    const std::vector<SurfaceCurve>& curves);

/// Refines `mesh` along `curves`, which must be free of conflicts
/// (findCurveConflicts empty). Throws std::invalid_argument otherwise.
/// Deterministic: new vertices are numbered by (edge index, t).
RefinedMesh refineAlongCurves(const TriMesh& mesh, const MeshTopology& topo,
                              const std::vector<SurfaceCurve>& curves);

/// The 3D position of a surface point.
Eigen::Vector3d surfacePointPosition(const TriMesh& mesh, const MeshTopology& topo, const SurfaceCurvePoint& p);

/// The 3D length of a curve.
double surfaceCurveLength(const TriMesh& mesh, const MeshTopology& topo, const SurfaceCurve& curve);

}  // namespace plush
