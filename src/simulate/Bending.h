// The fabric's bending: a small discrete-shell term on the dihedral angles
// of the sewn surface, with rest angle zero (the pieces are cut flat).
//
// Per hinge (an edge inside a piece, with its two triangles), the discrete
// shell energy of Grinspun et al. 2003, B/2 * |e|^2 / (A1 + A2) * theta^2,
// sums to B/2 * integral of (k1 + k2)^2 over the surface (exactly so for a
// cylinder on a regular grid of right or equilateral triangles; Grinspun's
// factor 3 belongs to a third of the hinge's area). For a flat rest
// state it is taken in the quadratic form of Bergou et al. 2006: theta is
// replaced by |sum_a c_a x_a| over the hinge's four vertices, with the
// coefficients c of the linearised dihedral angle at the flat rest hinge.
// The two agree to second order and for isometric bending, and the
// quadratic form has a constant, positive semidefinite Hessian that is blind
// to rigid motions. It is small next to the stretch (fabric bends easily)
// and is there to keep the solve well posed where the cloth is slack.
//
// Sewn edges (seams, darts) are hinges of no stiffness: two pieces meet
// there at whatever angle the stuffing gives them.
#pragma once

#include "simulate/SewnSurface.h"

#include <array>
#include <vector>

namespace plush {

struct BendingHinge {
  std::array<int, 4> vertex{};       // the edge's two ends, then the far corner of each triangle
  std::array<double, 4> coefficient{};  // c_a, 1/length
  double weight = 0.0;               // energy = weight / 2 * |sum c_a x_a|^2
};

/// Hinges of every unsewn edge between two triangles; `rigidity` in the
/// caller's units of energy (N mm with lengths in mm).
std::vector<BendingHinge> bendingHinges(const SewnSurface& surface, double rigidity);

double bendingEnergy(const std::vector<BendingHinge>& hinges, const std::vector<Eigen::Vector3d>& x);

}  // namespace plush
