// The total energy of a sewn surface under stuffing, as a function of its
// vertex positions x (3 per vertex, mm):
//     E(x) = sum of membrane energies (simulate/Membrane.h)
//          + bending (simulate/Bending.h)
//          - p V(x)
// with p the stuffing pressure and V the enclosed volume (divergence
// theorem). Stuffing is modelled as a gas: it pushes on the cloth with one
// pressure everywhere, which is the equilibrium of loose fibrefill as far
// as the shape goes. Its equilibria are the stuffed toy's shapes.
//
// The Hessian is assembled into a fixed sparse pattern (lower triangle,
// 3x3 blocks of the vertex pairs that share a triangle or a hinge), so the
// solver can order and analyse it once. The membrane and bending parts are
// positive semidefinite; the pressure part (-p d2V/dx2) is indefinite.
#pragma once

#include "simulate/Bending.h"
#include "simulate/Membrane.h"
#include "simulate/SewnSurface.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace plush {

class StuffingEnergy {
 public:
  /// Moduli in N/mm, rigidity in N mm, pressure in N/mm^2 (MPa).
  StuffingEnergy(const SewnSurface& surface, const MembraneModuli& moduli, double rigidity, double pressure);

  int dofs() const { return 3 * vertices_; }

  double energy(const Eigen::VectorXd& x) const;
  /// The energy, with its gradient in `gradient`.
  double energy(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const;
  /// The Hessian's lower triangle, in the pattern of `pattern()`.
  void hessian(const Eigen::VectorXd& x, Eigen::SparseMatrix<double>& H) const;
  const Eigen::SparseMatrix<double>& pattern() const { return pattern_; }
  /// Positions in `pattern()`'s values of the diagonal entries.
  const std::vector<int>& diagonal() const { return diagonal_; }

  double volume(const Eigen::VectorXd& x) const;
  /// p dV/dx: the force of the stuffing on the vertices.
  Eigen::VectorXd pressureForce(const Eigen::VectorXd& x) const;

  /// Triangles in each cloth state at x: taut, wrinkled, slack.
  std::array<int, 3> clothStates(const Eigen::VectorXd& x) const;

  double pressure() const { return pressure_; }
  const std::vector<MembraneElement>& elements() const { return elements_; }

 private:
  std::array<Eigen::Vector3d, 3> corners(const Eigen::VectorXd& x, int t) const;

  int vertices_ = 0;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<MembraneElement> elements_;
  MembraneModuli moduli_;
  std::vector<BendingHinge> hinges_;
  double pressure_ = 0.0;
  Eigen::SparseMatrix<double> pattern_;
  std::vector<int> triangleEntries_;  // per triangle 81 positions in the values (-1: upper triangle)
  std::vector<int> diagonal_;
  Eigen::VectorXd bendingValues_;     // the constant bending Hessian in the pattern's values
};

}  // namespace plush
