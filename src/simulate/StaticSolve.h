// The stuffed toy's static equilibrium: the positions where the fabric's
// forces balance the stuffing's, found by Newton's method on the total
// energy of simulate/StuffingEnergy.h from the model's shape.
//
// Each step solves (H + tau s I) d = -g by CHOLMOD's supernodal Cholesky (the
// pattern ordered and analysed once), H the Hessian and s its mean diagonal.
// The shift tau is a Levenberg-Marquardt regulariser: it grows (tenfold)
// until the factorisation is positive definite where the pressure term makes
// H indefinite, and shrinks after full steps. It also removes the six rigid
// motions, the null space of H (the energy does not change when the toy
// moves or turns): no vertex is pinned, and since the shift only damps the
// step, the equilibrium found is the undamped one. A backtracking line
// search (Armijo) on the energy takes the step, capped so that no vertex
// moves more than a share of the model's size at once.
//
// Converged when |g| <= tolerance * |p dV/dx| (2-norms): the force left
// unbalanced is that share of the stuffing's force. Nothing is stepped in
// time; the solve stops converged, or not converged with the reason and the
// figures it reached.
#pragma once

#include "simulate/Fabric.h"
#include "simulate/SewnSurface.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace plush {

struct SolveOptions {
  double gradientTolerance = 1e-6;  // |g| / |p dV/dx| to reach
  int maxIterations = 200;          // Newton steps
  double maxStepShare = 0.05;       // largest vertex move in one step, share of the bounding-box diagonal
  // Called after every Newton step (progress, or a trace): the step's
  // number, |g| / |p dV/dx| after it, the line search's share of the step
  // and the shift tau it was solved with.
  std::function<void(int step, double gradientRatio, double alpha, double tau)> onStep;
};

struct SolveResult {
  std::vector<Eigen::Vector3d> positions;  // the equilibrium (or where the solve stopped), mm
  bool converged = false;
  int iterations = 0;
  double gradientRatio = 0.0;   // |g| / |p dV/dx| at the end
  double energy = 0.0;          // N mm
  double volume = 0.0;          // mm^3
  int factorisations = 0;       // including the ones refused for a negative pivot
  int tautTriangles = 0, wrinkledTriangles = 0, slackTriangles = 0;
  std::string stopReason;       // empty when converged
  double seconds = 0.0;
};

/// Solves for `fabric` under `pressurePa` from `surface.positions`.
SolveResult solveStuffed(const SewnSurface& surface, const Fabric& fabric, double pressurePa,
                         const SolveOptions& options = {});

}  // namespace plush
