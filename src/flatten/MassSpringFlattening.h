// Mass-spring flattening with multilevel acceleration (the data-driven plush
// paper's section 5.4; the energy-release model of Wang, Smith and Yuen 2002
// solved coarse to fine on a mesh hierarchy).
//
// Every mesh edge is a spring whose rest length is its 3D length (boundary
// edges: the wanted seam lengths); the flat positions minimise
//   E = sum_e k_e (|x_i - x_j| - L_e)^2 / L_e,   k_e = 1 inside, boundaryStiffness on the boundary,
// from a flip-free start (the Boundary First Flattening result). Unlike the
// conformal start it spreads the length error over the piece instead of
// piling it into area change.
//
// Solver: nonlinear Gauss-Seidel. Each vertex moves to the minimum of a
// quadratic upper bound of its springs' energy (majorise-minimise, so the
// energy never rises); a move that would flip a triangle is halved until it
// does not, or dropped. The boundary lengths are made exact by an augmented
// Lagrangian on the boundary springs (their rest lengths are shifted by the
// remaining error), so both sides of a seam keep their lengths within 1e-5.
//
// Multilevel: Gauss-Seidel removes short-wavelength error fast and the long
// one slowly, so the piece is coarsened by independent half-edge collapses
// (about 4x fewer vertices per level, the boundary's order kept, no collapse
// that flips a triangle of the start), each coarse level is relaxed and its
// displacement is carried to the finer level by the barycentric coordinates
// each removed vertex had in its collapse fan.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

struct MassSpringOptions {
  int levels = 0;                   // 0 = automatic: coarsen until about 200 vertices; 1 = single level
  int maxIterationsPerLevel = 200;  // Gauss-Seidel sweeps per level
  double tolerance = 1e-7;          // stop a level when a sweep lowers the energy by less than this, relatively
  double boundaryStiffness = 100.0; // boundary springs this much stiffer than interior ones
};

struct MassSpringFlattening {
  std::vector<Eigen::Vector2d> uv;  // per vertex, same units as the 3D mesh
  double deformationRate = 0;       // sum over edges |l2D - l3D| / sum l3D
  double areaChange = 0;            // |A2D - A3D| / A3D
  int flippedTriangles = 0;
  int levels = 0;                   // levels of the hierarchy used
  int iterations = 0;               // Gauss-Seidel sweeps over all levels
  double energyStart = 0, energyEnd = 0;  // E of the start and of the result (the true rest lengths)
};

/// Relaxes `start` (a flip-free flattening of the disk `disk`, whose boundary
/// loop `boundaryLoop` runs counter-clockwise) to the spring energy's minimum.
/// `boundaryLengths[k]` is the wanted length of edge loop[k] -> loop[k+1]
/// (empty: the 3D lengths); the result keeps each within 0.1 % and has no
/// flipped triangle. Throws InvalidInput for a start or lengths of the wrong
/// size, a non-positive length, a loop that is not made of mesh edges, a
/// zero-length edge or a start with a flipped triangle.
MassSpringFlattening flattenMassSpring(const TriMesh& disk, const std::vector<int>& boundaryLoop,
                                       const std::vector<Eigen::Vector2d>& start,
                                       const Eigen::VectorXd& boundaryLengths,
                                       const MassSpringOptions& options = {});

}  // namespace plush
