// Structure lines (the data-driven paper's section 5.1): where two parts
// meet, the jagged chain of mesh edges between them is replaced by a smooth
// curve on the surface. Control points are taken on the chain by arc length
// and refined by a chord-height rule; a centripetal Catmull-Rom spline (a C1
// cubic that interpolates them without cusps or loops) runs through them;
// its samples are projected onto the mesh, and the projected polyline is
// traced across the faces into a curve of edge crossings that
// RefineAlongCurves can cut the mesh along.
#pragma once

#include "mesh/RefineAlongCurves.h"

#include <functional>
#include <vector>

namespace plush {

struct StructureLineOptions {
  // All lengths in mean edge lengths of the chain.
  double controlSpacing = 5.0;  // arc length between control points to start with
  double chordHeight = 1.0;     // a control point is added where the chain is farther than this from the chord
  double sampleSpacing = 0.25;  // between the spline's samples
  double snap = 0.15;           // edge crossings this close (fraction of the edge) to a vertex go through it
};

/// Indices into `path` (a vertex chain of mesh edges, first == last when
/// closed) of the control points: both ends, points every controlSpacing by
/// arc length, then, while the chain between two consecutive control points
/// is farther than chordHeight from their chord, its farthest vertex. Sorted.
std::vector<int> chordHeightControlPoints(const TriMesh& mesh, const std::vector<int>& path,
                                          const StructureLineOptions& options = {});

/// The point at parameter u in [0, 1] of the centripetal Catmull-Rom span
/// from p1 to p2 (p0 and p3 are its neighbours).
Eigen::Vector3d catmullRomPoint(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                const Eigen::Vector3d& p3, double u);

/// The structure line along `path` (as above, at least two edges), from
/// path.front() to path.back() through the control points, as a curve on
/// `mesh`. It passes through no vertex for which mayPassVertex is false
/// (its ends aside). Empty when the spline cannot be traced (the caller keeps
/// the chain). Deterministic.
SurfaceCurve structureLine(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& path,
                           const std::function<bool(int)>& mayPassVertex, const StructureLineOptions& options = {});

}  // namespace plush
