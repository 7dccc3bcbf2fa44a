// Mass-spring flattening with multilevel acceleration (the data-driven plush
// paper's section 5.4; the energy-release model of Wang, Smith and Yuen 2002
// solved coarse to fine on a mesh hierarchy).
//
// Every mesh edge is a spring whose rest length is its 3D length (or the
// options' restLength; boundary edges: the wanted seam lengths); the flat positions minimise
//   E = sum_e k_e (|x_i - x_j| - L_e)^2 / L_e   (k_e = 1 inside, boundaryStiffness on the boundary)
//     + sum_t lbar_t phi(A2D_t / A3D_t),  phi(r) = ln(r / 0.5)^2 for r < 0.5, else 0
// from a flip-free start (the Boundary First Flattening result). Unlike the
// conformal start it spreads the length error over the piece instead of
// piling it into area change. The barrier term is zero unless a triangle
// keeps less than half its area: without it, springs on a piece with too
// much area for the plane (a hemisphere) crumple the middle into
// near-degenerate triangles; with it no triangle can flip.
//
// Solver (MassSpringFlattening.cpp): Laplacian-preconditioned steps (the
// global step of Liu et al. 2013's fast mass-spring solver) with Anderson
// acceleration and backtracking, so the energy never rises; the boundary
// lengths are made exact by an augmented Lagrangian, within 1e-5.
//
// Multilevel: the piece is coarsened by independent half-edge collapses
// (about 4x fewer vertices per level, the boundary's order kept, no collapse
// that flips a triangle of the start; coarse rest lengths measured in the
// unfolded one-rings), each coarse level is relaxed and carried to the finer
// level by barycentric coordinates. With this solver the hierarchy saves
// little: the iterations it needs hardly depend on the mesh size or on how
// close the start is (see tests/bench/bench_mass_spring.cpp); levels = 1 is
// the faster choice on pieces from Boundary First Flattening.
#pragma once

#include "mesh/TriMesh.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace plush {

/// The rest length of the edge between two vertices of the disk.
using EdgeLength = std::function<double(int a, int b)>;

struct MassSpringOptions {
  int levels = 0;                   // 0 = automatic: coarsen until about 200 vertices; 1 = single level
  int maxIterationsPerLevel = 200;  // iterations per level (the finest may go on while the boundary is off by > 1e-4)
  double tolerance = 1e-7;          // stop a level when an iteration lowers the energy by less than this, relatively
  double boundaryStiffness = 100.0; // boundary springs this much stiffer than interior ones
  // Rest lengths other than the 3D ones (the stuffing compensation's); empty:
  // the distances of the disk's positions.
  EdgeLength restLength;
};

struct MassSpringFlattening {
  std::vector<Eigen::Vector2d> uv;  // per vertex, same units as the 3D mesh
  double deformationRate = 0;       // sum over edges |l2D - l3D| / sum l3D
  double areaChange = 0;            // |A2D - A3D| / A3D
  int flippedTriangles = 0;
  int levels = 0;                   // levels of the hierarchy used
  int iterations = 0;               // over all levels
  double energyStart = 0, energyEnd = 0;  // E (above) of the start and of the result
};

/// Relaxes `start` (a flip-free flattening of the disk `disk`, whose boundary
/// loop `boundaryLoop` runs counter-clockwise) to the spring energy's minimum.
/// `boundaryLengths[k]` is the wanted length of edge loop[k] -> loop[k+1]
/// (empty: the 3D lengths); the result keeps each within 0.1 % and has no
/// flipped triangle. Throws InvalidInput for a start or lengths of the wrong
/// size, a non-positive length, a loop that is not the mesh's whole boundary
/// in its triangles' direction, a zero-length edge or a start with a flipped
/// triangle; SolverFailure when the boundary lengths cannot be met.
MassSpringFlattening flattenMassSpring(const TriMesh& disk, const std::vector<int>& boundaryLoop,
                                       const std::vector<Eigen::Vector2d>& start,
                                       const Eigen::VectorXd& boundaryLengths,
                                       const MassSpringOptions& options = {});

}  // namespace plush
