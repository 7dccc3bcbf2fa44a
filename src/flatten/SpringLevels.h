// The levels of the mass-spring flattening's hierarchy: the disk coarsened
// by edge collapses (boundary vertices kept in order, collapses that would
// spoil a triangle of the start refused), each level's springs, rest lengths
// and triangles, and how the vertices each coarser level removed follow it.
#pragma once

#include "flatten/MassSpringFlattening.h"
#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace plush::springs {

using Vec2 = Eigen::Vector2d;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

inline double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) { return 0.5 * cross(b - a, c - a); }

// How a removed vertex follows the coarser level: inside, by its barycentric
// coordinates in a triangle of its collapse fan (in the start); on the
// boundary, by the similarity that carries the coarse boundary edge t[0] ->
// t[1] that replaced it (extrapolating a fan triangle would amplify any
// squeeze of that triangle, since the vertex lies outside it).
struct Step {
  int v;
  std::array<int, 3> t;
  Eigen::Vector3d w;
  bool boundary = false;
};

// One level of the hierarchy, in local vertex indices.
struct Level {
  std::vector<int> vertex;  // local -> vertex of the disk
  std::vector<std::array<int, 3>> triangles;
  std::vector<double> restArea, barrierWeight;  // per triangle
  std::vector<int> springA, springB;
  std::vector<double> rest, weight;  // weight = k / rest
  std::vector<int> boundarySprings;
  std::vector<int> adjOffset, adjVertex, adjSpring;  // vertex -> (neighbour, spring)
  std::vector<int> triOffset, triIndex;              // vertex -> incident triangles
  // From the next coarser level into this one.
  std::vector<int> coarseToHere;
  std::vector<Step> steps;  // in removal order
  int size() const { return static_cast<int>(vertex.size()); }
};

/// The hierarchy of `disk` (boundary `loop`, flattened at `start`, boundary
/// edges wanted at `wanted` long, rest lengths from `length`), finest level
/// first: `levels` of them when positive, else down to about 200 vertices.
std::vector<Level> springLevels(const TriMesh& disk, const std::vector<int>& loop, const std::vector<Vec2>& start,
                                const Eigen::VectorXd& wanted, const EdgeLength& length, int levels,
                                double boundaryStiffness);

}  // namespace plush::springs
