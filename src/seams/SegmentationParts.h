// Segmentation seams: the mesh cut into parts by CGAL's Shape Diameter
// Function segmentation (Shapira et al. 2008). Seams may then run along the
// part boundaries, which follow the narrow necks between limbs and body.
// CGAL stays inside SegmentationParts.cpp.
#pragma once

#include "mesh/TriMesh.h"

#include <vector>

namespace plush {

struct SegmentationOptions {
  int clusters = 5;            // k of CGAL's segmentation_from_sdf_values
  double smoothing = 0.26;     // lambda of its graph cut
  double minPartArea = 0.02;   // parts with less than this fraction of the total surface area are merged
  int threads = 0;             // of the SDF's rays (0: all cores); its values are the same for any count
};

struct SegmentationParts {
  std::vector<int> facePart;   // part id per triangle, 0..parts-1, connected parts, numbered by first face
  int parts = 0;
  std::vector<double> sdf;     // the raw SDF value per triangle (CGAL, postprocessed), for display
};

/// Precondition: closed, oriented manifold TriMesh (as after plush::prepareMesh). Deterministic.
/// Throws SolverFailure (mesh/Errors.h) if CGAL fails.
/// `sdf` is CGAL's postprocessed SDF: smoothed and linearly normalised to [0, 1].
/// A part below minPartArea is merged into the neighbour with which it shares
/// the longest boundary; only a part with no neighbour (a whole small
/// connected component of the mesh) can stay below it.
/// Throws InvalidInput if the mesh is empty or clusters < 1. With fewer distinct SDF values than
/// clusters (tiny or regular meshes) k is lowered to their number.
SegmentationParts segmentParts(const TriMesh& mesh, const SegmentationOptions& options = {});

/// Same, reusing SDF values computed before (the SDF takes most of the time; re-segmenting with another k or lambda is then cheap).
/// `sdf` is SegmentationParts::sdf of the same mesh; throws InvalidInput if
/// it has the wrong size or values outside [0, 1].
SegmentationParts segmentPartsFromSdf(const TriMesh& mesh, const std::vector<double>& sdf, const SegmentationOptions& options);

}  // namespace plush
