// Editing a model by parts (the data-driven paper's section 6.3): a part is
// cut out and closed into a component (componentization), moved, turned or
// scaled, and merged back: the rest's hole is repaired the same way and the
// two are unioned, so the seam stage sees one watertight model whose
// intersection curve is a structure line.
#pragma once

#include "Choices.h"
#include "mesh/TriMesh.h"

#include <string>
#include <vector>

namespace plush {

struct ModelParts {
  std::vector<int> facePart;  // per triangle, 0..parts-1
  int parts = 0;
  std::string source;         // "face labels", "segmentation" or "learned segmentation"
  std::vector<std::string> categories;  // per part, its category ("head", "arm", ...) when learned; else empty
};

/// The parts of a closed, prepared model: its face labels (components,
/// materials) when it has two or more, else those of `segmenter` refined by
/// the graph cut: the shape-diameter-function segmentation split at creases
/// (parts/RefineSegmentation) or the point network's (parts/LearnedParts).
ModelParts modelParts(const TriMesh& mesh, Segmenter segmenter = Segmenter::Sdf);

struct PartSummary {
  double areaFraction = 0.0;  // of the model's surface
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the part's surface
};

/// One summary per part.
std::vector<PartSummary> summarizeParts(const TriMesh& mesh, const ModelParts& parts);

/// The faces of part `part` as a mesh (all of `mesh`'s vertices, so the same indices).
TriMesh partSurface(const TriMesh& mesh, const std::vector<int>& facePart, int part);

/// The part of the face nearest to `point` (a point on the surface, as the views pick it).
int partNear(const TriMesh& mesh, const std::vector<int>& facePart, const Eigen::Vector3d& point);

struct PartPlacement {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();      // in mesh units
  Eigen::Vector3d rotationDegrees = Eigen::Vector3d::Zero();  // about x, then y, then z, through the part's centroid
  double scale = 1.0;                                          // about the part's centroid

  bool isIdentity() const { return translation.isZero() && rotationDegrees.isZero() && scale == 1.0; }
};

struct EditedModel {
  TriMesh mesh;       // closed and manifold; faceLabel: the input's labels on the rest, partLabel on the part
  int partLabel = 0;  // the part's own label (its face label when parts are face labels, else a new one)
  int restHoles = 0;  // holes filled in the rest, where the part was
};

/// Part `part` of `mesh` (closed, prepared; facePart as modelParts gives)
/// moved by `placement` and merged back: remeshed to the model's mean edge
/// length, the intersection curve kept. Throws InvalidInput for a part that
/// does not exist, a placement that does not move it, a scale that is not positive, or a part moved off the
/// rest (the union would not be one surface); SolverFailure if CGAL fails.
EditedModel editPart(const TriMesh& mesh, const std::vector<int>& facePart, int part, const PartPlacement& placement);

}  // namespace plush
