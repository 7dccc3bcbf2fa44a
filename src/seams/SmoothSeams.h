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
  double lengthOnEdges = 0.0;        // the seams before, mesh units
  double lengthSmoothed = 0.0;       // and after
  double zigZagRatio() const { return lengthSmoothed > 0 ? lengthOnEdges / lengthSmoothed : 1.0; }
};

/// `kinds` and `w`: per edge of `topo`; `nodes`: vertices that end segments.
SmoothedSeamMesh smoothSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<std::uint8_t>& kinds,
                             const std::vector<double>& w, const std::vector<int>& nodes);

}  // namespace plush
