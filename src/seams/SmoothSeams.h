// The final seams made smooth (DESIGN.md section 4, "Seam smoothing"): every
// segment straightened on the surface inside its corridor, the mesh refined
// along the straightened curves, and the seam kinds and the seam cost W
// carried over to the refined mesh's edges, so that flattening, recuts and
// the pattern work on the refined mesh as on any other.
#pragma once

#include "mesh/MeshTopology.h"

#include <cstdint>
#include <vector>

namespace plush {

struct SmoothedSeamMesh {
  TriMesh mesh;                      // refined; the input's vertices keep their indices
  MeshTopology topo;
  std::vector<std::uint8_t> kinds;   // per refined edge: the seams
  std::vector<double> w;             // per refined edge: W of the input edge or face it lies in
  int segments = 0, straightened = 0;
  int structureLines = 0;            // of those straightened: part boundaries drawn as structure lines
  // Seam lengths in mesh units: on the input's edges, all pulled taut (part
  // boundaries: as structure lines), and as shipped (so, except where a
  // piece check kept a segment on its edges).
  double lengthOnEdges = 0.0, lengthTaut = 0.0, lengthShipped = 0.0;
};

struct SmoothSeamsOptions {
  // Check every piece after straightening; a failing piece's seams are
  // pulled taut between closer anchors, and last put back on their edges
  // (the candidates need no check: the removal checks what it keeps).
  bool verifyPieces = false;
  double maxAreaChange = 0.05;  // h, for the check
  double maxMeanDistortion = 0.175;
  int threads = 2;
  // Part boundaries (segmentation seams) become structure lines, splines
  // along the boundary (parts/StructureLine), not taut strings.
  bool structureLines = true;
  // Edges (of the mesh smoothed) whose segments stay on their edges: the
  // centre seams of a symmetric mesh, which lie on its mirror plane.
  std::vector<int> keptOnEdges;
};

/// `kinds` and `w`: per edge of `topo`; `nodes`: vertices that end segments.
SmoothedSeamMesh smoothSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                             const std::vector<double>& w, const std::vector<int>& nodes,
                             const SmoothSeamsOptions& options = {});

/// The seams unchanged on `mesh` itself, in the same form (smoothing off);
/// lengthTaut still says how long they would be pulled taut.
SmoothedSeamMesh seamsOnEdges(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                              const std::vector<double>& w, const std::vector<int>& nodes);

}  // namespace plush
