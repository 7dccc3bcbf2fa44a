// ARAP refinement of a flattening with its boundary held (Liu et al. 2008,
// "A local/global approach to mesh parameterization"): each triangle is
// given the rotation that best maps its 3D shape onto its flat one (local
// step), then the interior is placed to fit all the rotated triangles at
// once (global step, the cotangent Laplacian's interior block: the matrix
// the harmonic extension already factorised).
//
// Why: with the outline fixed, the harmonic extension is the conformal map,
// which piles a curved piece's stretch up where the curvature is and can
// fold triangles where the outline is not convex. The fabric inside a fixed
// outline behaves more like the as-rigid-as-possible map: it spreads the
// stretch and unfolds those triangles. The outline (what is cut and sewn)
// and so the piece's total flat area do not change.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace plush {

/// Local/global steps the piece checks and the pattern take at most: with
/// every check relaxed, more steps gave the same patterns.
constexpr int kArapIterations = 5;

/// Per triangle, half the cotangent of the corner opposite edge t[k] t[k+1].
using HalfCotangents = std::vector<std::array<double, 3>>;

/// What the global step needs from the flattening's own factorisation.
struct InteriorSystem {
  const std::vector<int>* interiorIndex = nullptr;  // per disk vertex: row in A_II, or -1 on the boundary
  int interiorCount = 0;
  /// x_I = A_II^-1 rhs, for a (interiorCount x 2) rhs.
  std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)> solve;
  /// -(A_IB x_B) for the boundary positions of `uv`, (interiorCount x 2).
  std::function<Eigen::MatrixXd(const std::vector<Eigen::Vector2d>& uv)> boundaryTerm;
};

/// Told the placement after each step: true stops there.
using ArapDone = std::function<bool(const std::vector<Eigen::Vector2d>& uv)>;

/// Up to `iterations` local/global steps on `uv` (a flattening of `disk`),
/// fewer when `done` says so; the boundary vertices stay where they are.
void arapRefine(const TriMesh& disk, const HalfCotangents& halfCot, const InteriorSystem& system,
                std::vector<Eigen::Vector2d>& uv, int iterations, const ArapDone& done = {});

}  // namespace plush
