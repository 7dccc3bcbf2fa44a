// From the final seams to the pattern: pieces cut open, flattened with one
// shared length per seam edge, seam sides found along the outlines, scaled
// to millimetres (Layout makes them into sheets).
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/Normalize.h"
#include "pattern/Pattern.h"
#include "seams/Pieces.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plush {

struct PatternOptions {
  double targetSizeMm = 300.0;   // largest extent of the sewn toy
  // After the joint closing, relax every piece by the multilevel mass-spring
  // model (flatten/MassSpringFlattening), its outline edges held at their
  // closed lengths; a piece it cannot relax without flips keeps its closing.
  bool massSpring = false;
  // > 0: a piece whose area changes by more than this after the joint
  // closing is treated as a folded one: its seam edges get stiffer and the
  // closing is solved again, so its neighbours give way. (The removal passed
  // it on its own lengths; the shared ones can push it just over h.)
  double maxAreaChange = 0.0;
};

struct PatternInput {
  const TriMesh* mesh = nullptr;          // normalised, with sourceFace and sourceVertex
  const MeshTopology* topo = nullptr;
  NormalizeTransform transform;           // mesh = (input - center) * scale
  std::vector<std::uint8_t> edgeKinds;    // final seams (SeamKind bits per edge)
  std::vector<double> w;                  // seam cost per edge (segment costs)
  std::vector<int> nodes;                 // vertices that end seam segments (extreme points)
  std::string meshName;
  int inputVertices = 0, inputFaces = 0;
};

/// Throws SolverFailure when a piece is not a disk or cannot be flattened.
/// `pieces`, when given, receives the face components the pattern's pieces
/// are made of (same order).
Pattern assemblePattern(const PatternInput& input, const PatternOptions& options = {},
                        PieceSet* pieces = nullptr);

}  // namespace plush
