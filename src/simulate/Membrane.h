// The fabric as a membrane: one triangle's stretch energy, its gradient and
// Hessian, with the flat triangle as the rest shape.
//
// Green strain E = (F^T F - I) / 2 of the deformation gradient F (3x2) from
// the rest triangle (x along the grain, y across) to its place in space.
// Taut cloth is an orthotropic Saint Venant-Kirchhoff membrane without
// Poisson coupling:
//     W(E) = Ya E11^2 / 2 + Yc E22^2 / 2 + 2 G E12^2        (per rest area)
// with Ya, Yc the stretch moduli along and across the grain and G the shear
// modulus (simulate/Fabric.h). Cloth cannot carry compression: it wrinkles
// or gathers instead. The energy is relaxed as in tension-field theory
// (Pipkin 1986): the cloth may take up any wrinkling strain at no cost,
//     W_rel(E) = min over positive semidefinite V of W(E + V)
//              = max over positive semidefinite stresses S of S:E - S:C^-1:S / 2.
// Three states follow: taut (the stress C:E is positive semidefinite, and
// W_rel = W), wrinkled (tension along one direction t only: W_rel is the
// largest over t of Y(t) (t.E.t)^2 / 2, Y(t) the uniaxial modulus along t),
// and slack (E negative semidefinite: no energy). W_rel is convex in E and
// continuously differentiable; its Hessian in E, exact in every state, is
// positive semidefinite, and so is the stress, so the element Hessian below
// (material plus geometric stiffness) is positive semidefinite without
// projection.
//
// Units are the caller's: with lengths in mm and moduli in N/mm the energy
// is in N mm.
#pragma once

#include <Eigen/Core>

#include <array>

namespace plush {

struct MembraneModuli {
  double along = 0.0, across = 0.0, shear = 0.0;  // Ya, Yc, G
};

/// One triangle's rest shape: the inverse of its rest edge matrix
/// [r1 - r0, r2 - r0] and its rest area.
struct MembraneElement {
  Eigen::Matrix2d restInverse = Eigen::Matrix2d::Identity();
  double area = 0.0;
};

MembraneElement membraneElement(const std::array<Eigen::Vector2d, 3>& rest);

/// The state of the cloth in a triangle.
enum class ClothState { Taut, Wrinkled, Slack };

/// Energy of the triangle with corners x; with `gradient` (9: corner 0's
/// x, y, z, then corner 1's, ...) and `hessian` (9x9) when not null.
double membraneEnergy(const MembraneElement& element, const MembraneModuli& moduli,
                      const std::array<Eigen::Vector3d, 3>& x, Eigen::Matrix<double, 9, 1>* gradient = nullptr,
                      Eigen::Matrix<double, 9, 9>* hessian = nullptr, ClothState* state = nullptr);

/// The Green strain of the triangle (2x2, in the grain frame).
Eigen::Matrix2d greenStrain(const MembraneElement& element, const std::array<Eigen::Vector3d, 3>& x);

}  // namespace plush
