// Training data for the point network: points on a generated toy's surface
// with the category of the part each lies on, drawn straight from the parts'
// exact surfaces (no union to mesh, so thousands of toys take seconds), and
// toys whose parts blend into each other without a crease, where the shape
// diameter function cannot find the junction.
#pragma once

#include "learn/PointCloud.h"
#include "parts/ToyModel.h"

#include <cstdint>

namespace plush {

struct ToyPointOptions {
  int points = 1024;
  // Smooth junctions: the surface where -blend log(sum exp(-d_i / blend))
  // is zero (d_i the parts' signed distances), a fillet about blend wide
  // where parts meet; 0: the union, with creases.
  double blend = 0.0;
  // As the paper augments its toys: turned about the up axis (any angle),
  // tilted a little, scaled unevenly, mirrored left to right, jittered.
  bool augment = true;
  bool normalize = true;   // scaled into the unit ball as normalizeCloud does; false: in the toy's units
  std::uint64_t seed = 0;  // the draw of points and augmentation
};

/// Points on `toy`'s surface with their outward normals and the category of
/// their part, normalised as normalizeCloud does. The same options give the
/// same cloud on every machine.
PointCloud toyPoints(const ToyModel& toy, const ToyPointOptions& options);

/// The smooth-junction signed distance above (the union's with blend 0).
double blendedDistance(const ToyModel& toy, const Eigen::Vector3d& p, double blend);

/// `mesh` (the toy's union) with its vertices moved onto the smooth-junction
/// surface of `blend`: its creases become fillets, the faces stay as they are.
TriMesh blendJunctions(const TriMesh& mesh, const ToyModel& toy, double blend);

}  // namespace plush

namespace plush {

/// The toys the shipped segmenter learns from: `toys` generated toys from
/// seed `firstSeed` on (the held-out toys of the tests and measurements are
/// the seeds below it), `smoothShare` of the clouds with smooth junctions
/// of a blend drawn in [minBlend, maxBlend].
struct ToyTrainingSet {
  int toys = 2000;
  unsigned firstSeed = 10000;
  double smoothShare = 0.5;
  double minBlend = 0.03, maxBlend = 0.1;
  int points = 1024;
};

/// The `index`-th training cloud: toy index % toys, its own augmentation
/// and junctions drawn from `index`.
PointCloud trainingCloud(const ToyTrainingSet& set, std::uint64_t index);

}  // namespace plush
