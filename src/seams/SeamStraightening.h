// SeamStraightening: seams are shortest edge paths and so zig-zag along the
// mesh edges. Each seam segment is pulled taut on the surface inside its
// corridor (the faces on the inside of its turns), and the mesh is refined so
// the straightened curves are edge paths of the new mesh.
//
// The shortest path in a corridor is exact: the corridor's triangle strip is
// unfolded into the plane and the funnel (string-pulling) algorithm finds the
// taut string through it. End nodes stay fixed; a closed loop keeps its first
// vertex. A segment whose curve would meet another seam anywhere but at a
// shared end node is routed through its own vertices near the contact, and
// kept on its edges when that is not enough, so the result is always valid.
#pragma once

#include "mesh/RefineAlongCurves.h"
#include "seams/SeamGraph.h"

#include <array>
#include <cstdint>
#include <vector>

namespace plush {

struct StraightenOptions {
  // Crossings within this fraction of an edge's length from one of its ends
  // go through that vertex instead, so refinement makes no slivers.
  double snap = 0.15;
  bool keepTexture = true;  // texture seams (kinds & kTexture) follow the texture: not moved
  std::vector<char> keepOnEdges;  // per segment (may be empty): nonzero keeps it on its edges
  // Beyond the inside-of-the-turn corridor: where the taut string bends at
  // one of the path's own vertices, try that vertex's fan on the other side of
  // the path and keep it when the string gets shorter (off: it left the
  // seams no straighter, for much more time).
  bool flipAtBends = false;
  // Segments of these kinds (texture aside) become structure lines: a
  // spline along the chain, projected onto the surface (parts/StructureLine),
  // instead of the taut string; where that cannot be traced or meets another
  // seam, the taut string, else the edges.
  std::uint8_t structureLineKinds = 0;
};

struct StraightenedSeams {
  // Refined: vertices 0..V-1 are the input's (same place, same index), new
  // ones appended, each on an input edge; triangles keep their parent's
  // orientation, faceLabel and sourceFace; sourceVertex -1 for new vertices.
  TriMesh mesh;
  std::vector<int> parentTriangle;                // per refined triangle: the input triangle it lies in
  std::vector<std::array<int, 2>> newVertexEdge;  // per new vertex V + i: the input edge (a < b) it lies on
  std::vector<double> newVertexT;                 // and its parameter from newVertexEdge[i][0]
  std::vector<std::vector<int>> paths;  // per input segment: its vertex path in the refined mesh, same end nodes
  std::vector<SurfaceCurve> curves;     // per input segment: the same path on the input mesh
  std::vector<bool> straightened;       // false: kept on its edges (texture, conflict, nothing to gain)
  std::vector<bool> structureLine;      // straightened as a structure line (else pulled taut)
  std::vector<double> segmentLengthBefore, segmentLengthAfter;  // 3D lengths per segment
  double lengthBefore = 0, lengthAfter = 0;                     // their sums
};

/// Straightens `segments` (from seamSegments: they meet only at their end
/// nodes) on `mesh` (closed, consistently oriented, manifold) and refines the
/// mesh along them. Segments whose corridor cannot be walked (open or
/// non-manifold star) stay on their edges. Deterministic.
StraightenedSeams straightenSeams(const TriMesh& mesh, const MeshTopology& topo,
                                  const std::vector<SeamSegment>& segments, const StraightenOptions& options = {});

/// The zig-zag measure: length on edges / straightened length, over all
/// segments (>= 1; 1 when nothing was straightened) ...
double zigZagRatio(const StraightenedSeams& seams);
/// ... and for one segment.
double zigZagRatio(const StraightenedSeams& seams, int segment);

}  // namespace plush
