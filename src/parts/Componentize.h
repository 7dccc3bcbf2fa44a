// Componentization (the data-driven paper's section 4.2): each part of a
// segmented watertight model becomes a closed component of its own, its
// holes (where it met the other parts) filled with refined, faired patches
// (CGAL's triangulate_refine_and_fair_hole: the fill gets the density of the
// hole's boundary and bi-Laplacian fairing). The part's own faces and
// vertices are kept as they are.
#pragma once

#include "mesh/TriMesh.h"

#include <vector>

namespace plush {

struct PartComponent {
  int part = 0;            // the label it came from
  TriMesh mesh;            // closed: the part's faces first, then the fill
  int partFaces = 0;       // how many of mesh's triangles are the part's own
  int holes = 0, faired = 0;
};

/// One component per connected piece of each label of `facePart` (per
/// triangle of `mesh`, a closed manifold), in order of label then first face.
/// A piece whose border touches itself at a vertex is opened there first
/// (the vertex is split), so every hole is a simple loop.
std::vector<PartComponent> componentize(const TriMesh& mesh, const std::vector<int>& facePart);

}  // namespace plush
