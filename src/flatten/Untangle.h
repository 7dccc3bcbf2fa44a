// Unfolding a few flipped triangles of a flattening by moving their
// interior corners, with the outline held.
//
// The harmonic extension's cotangent weights turn negative across an angle
// over 90 degrees, so it is not bound to keep triangles the right way round:
// a sliver of the input (a corner near 180 degrees, on the outline) folds
// under the slightest change of its piece's outline, and ARAP, held by the
// same neighbours, keeps it folded.
// Moving the fold's interior corner towards the middle of its neighbours
// mends it without touching the outline, so both sides of every seam stay.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

/// Moves each interior corner of a flipped triangle of `disk` (under `uv`)
/// towards the centroid of its neighbours, by the largest of the steps 1,
/// 1/2, 1/4, 1/8 of the way that leaves every triangle around it the right
/// way round (none: it stays). `loop`: the disk's boundary loop, held.
/// Returns the number of triangles still flipped.
int untangleFlips(const TriMesh& disk, const std::vector<int>& loop, std::vector<Eigen::Vector2d>& uv);

}  // namespace plush
