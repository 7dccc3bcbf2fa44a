// Point clouds from meshes, put in the frame the point network was trained
// in: sampled over the surface by area, centred and scaled into the unit ball.
#pragma once

#include "learn/PointCloud.h"
#include "mesh/TriMesh.h"

#include <cstdint>
#include <vector>

namespace plush {

/// `count` points spread over `mesh` by area (the same for the same `seed`
/// on every machine), each with its face's normal; the face of each point
/// in `face` when given.
PointCloud surfacePoints(const TriMesh& mesh, int count, std::uint64_t seed, std::vector<int>* face = nullptr);

/// Moves the cloud's bounding-box centre to the origin and scales it so its
/// farthest point is at distance 1. A cloud of one point stays where it is.
void normalizeCloud(PointCloud& cloud);

/// Turns positions and normals by `rotation`.
void rotateCloud(PointCloud& cloud, const Eigen::Matrix3d& rotation);

}  // namespace plush
