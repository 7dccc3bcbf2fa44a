// The second half of the pipeline in one call: seam candidates, greedy
// removal, pattern assembly (DESIGN.md section 4, "Seam candidates" to
// "Flatten"), with the seconds of each stage.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/Normalize.h"
#include "pattern/AssemblePattern.h"
#include "pattern/Pattern.h"
#include "seams/SeamRemoval.h"
#include "seams/SmoothSeams.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plush {

struct PatternRequest {
  const TriMesh* mesh = nullptr;       // prepared (normalised) mesh
  NormalizeTransform transform;
  std::vector<double> w;               // seam cost per buildTopology(*mesh) edge
  std::vector<int> extremePoints;      // vertices
  bool segmentation = false;           // add part boundaries (CGAL SDF segmentation) as candidates
  int segmentationClusters = 5;
  double segmentationSmoothing = 0.26;
  std::string meshName;
  int inputVertices = 0, inputFaces = 0;
  bool smoothSeams = true;             // straighten the final seams, refine the mesh along them
  SeamRemovalOptions removal;
  PatternOptions layout;
  int threads = 2;
};

struct PatternResult {
  Pattern pattern;
  std::vector<std::uint8_t> candidateKinds;  // per edge, before removal
  // The mesh the pattern was cut from: the input refined along the smoothed
  // seams (or the input itself without smoothing), its seam edges (the
  // final ones, recuts included) and the piece of each of its triangles.
  TriMesh seamMesh;
  std::vector<std::uint8_t> seamMeshKinds;
  std::vector<int> seamMeshPiece;
  SeamRemovalStats removal;
  int recutRounds = 0;                       // assemblies redone after cutting failing pieces
};

/// Throws SolverFailure when a stage fails.
PatternResult makePattern(const PatternRequest& request);

}  // namespace plush
