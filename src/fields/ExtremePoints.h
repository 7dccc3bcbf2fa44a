// Extreme points: the vertices where the conformal factor u is a strict
// extremum over the 2-ring (seed, chapter 5.1). Minima are the tips of
// protrusions (ears, paws, horns, tail); maxima sit in saddle-shaped or
// concave regions (neck, armpits).
#pragma once

#include "mesh/MeshTopology.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

// A toy has a few dozen tips worth a seam (limbs, fingers, ears, horns,
// tail); a bumpy mesh has many more strict extrema, and all pairs of them
// make a candidate graph the removal cannot thin out within its work budget.
constexpr int kDefaultMaxExtremePoints = 48;

struct ExtremePoint {
  int vertex = -1;
  double value = 0.0;      // u at the vertex
  bool protrusion = false; // a minimum of u
};

struct ExtremePointOptions {
  /// Keep at most this many, strongest (largest |u|) first; 0: sqrt(|V|),
  /// but no more than kDefaultMaxExtremePoints.
  int maxCount = 0;
  /// Ignore extrema with |u| below this: on a sphere u is discretisation
  /// noise of order 1e-3, a real tip has |u| well above 0.1 (u is dimensionless).
  /// Minima count only where u < 0 and maxima only where u > 0.
  double minMagnitude = 0.05;
};

/// Input: topology of the mesh, u per vertex (mean zero).
/// Output: extreme points sorted by decreasing |u|.
std::vector<ExtremePoint> findExtremePoints(const MeshTopology& topo, const Eigen::VectorXd& u,
                                            const ExtremePointOptions& options = {});

}  // namespace plush
