#include "simulate/StaticSolve.h"

#include "simulate/StuffingEnergy.h"

#include <Eigen/CholmodSupport>

#include <chrono>
#include <cmath>

namespace plush {
namespace {

double boundingDiagonal(const std::vector<Eigen::Vector3d>& x) {
  if (x.empty()) return 0.0;
  Eigen::Vector3d lo = x[0], hi = x[0];
  for (const auto& p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

double largestVertexMove(const Eigen::VectorXd& d) {
  return Eigen::Map<const Eigen::Matrix3Xd>(d.data(), 3, d.size() / 3).colwise().norm().maxCoeff();
}

}  // namespace

SolveResult solveStuffed(const SewnSurface& surface, const Fabric& fabric, double pressurePa,
                         const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Internally mm and N: N/m -> N/mm, N m -> N mm, Pa -> N/mm^2.
  const MembraneModuli moduli{fabric.alongNPerM * 1e-3, fabric.acrossNPerM * 1e-3, shearModulus(fabric) * 1e-3};
  const StuffingEnergy energy(surface, moduli, fabric.bendingNm * 1e3, pressurePa * 1e-6);
  const int n = energy.dofs();
  Eigen::VectorXd x(n);
  for (int v = 0; v < surface.numVertices(); ++v) x.segment<3>(3 * v) = surface.positions[v];
  const double maxStep = options.maxStepShare * boundingDiagonal(surface.positions);

  SolveResult result;
  Eigen::SparseMatrix<double> H = energy.pattern();
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  // An indefinite Hessian is expected (the shift below grows until it is
  // not): CHOLMOD stops at the first bad pivot and says nothing.
  llt.cholmod().print = 0;
  llt.cholmod().quick_return_if_not_posdef = 1;
  llt.analyzePattern(H);
  constexpr double kTauMin = 1e-10;
  double tau = 1e-8;
  Eigen::VectorXd g, trialGradient;
  double e = energy.energy(x, g);
  if (options.onStep) options.onStep(0, g.norm() / energy.pressureForce(x).norm(), 0.0, tau);
  for (;;) {
    const double force = energy.pressureForce(x).norm();
    result.gradientRatio = force > 0 ? g.norm() / force : g.norm();
    if (result.gradientRatio <= options.gradientTolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations >= options.maxIterations) {
      result.stopReason = "stopped after " + std::to_string(result.iterations) + " Newton steps";
      break;
    }
    ++result.iterations;
    energy.hessian(x, H);
    double meanDiagonal = 0;
    for (int k : energy.diagonal()) meanDiagonal += std::fabs(H.valuePtr()[k]);
    meanDiagonal /= n;
    const Eigen::VectorXd unshifted = Eigen::Map<const Eigen::VectorXd>(H.valuePtr(), H.nonZeros());
    bool definite = false;
    for (int attempt = 0; attempt < 40 && !definite; ++attempt) {
      Eigen::Map<Eigen::VectorXd>(H.valuePtr(), H.nonZeros()) = unshifted;
      for (int k : energy.diagonal()) H.valuePtr()[k] += tau * meanDiagonal;
      llt.factorize(H);
      ++result.factorisations;
      definite = llt.info() == Eigen::Success;
      if (!definite) tau = std::max(10 * tau, 1e-8);
    }
    if (!definite) {
      result.stopReason = "no shift made the Hessian positive definite";
      break;
    }
    Eigen::VectorXd d = llt.solve(-g);
    if (const double move = largestVertexMove(d); move > maxStep) d *= maxStep / move;
    const double slope = g.dot(d);
    if (!(slope < 0)) {
      tau = std::max(10 * tau, 1e-8);
      continue;
    }
    // Backtracking; near the equilibrium the energy's change drowns in its
    // rounding, and a full step that lowers the force is taken instead.
    const double rounding = 1e-12 * (std::fabs(e) + energy.pressure() * std::fabs(energy.volume(x)));
    double alpha = 1.0;
    bool accepted = false;
    Eigen::VectorXd trial;
    for (int k = 0; k < 40 && !accepted; ++k, alpha *= 0.5) {
      trial = x + alpha * d;
      const double et = energy.energy(trial);
      if (et <= e + 1e-4 * alpha * slope) {
        accepted = true;
      } else if (k == 0 && std::fabs(et - e) <= rounding) {
        energy.energy(trial, trialGradient);
        accepted = trialGradient.norm() < g.norm();
      }
      if (accepted) break;
    }
    if (!accepted) {
      result.stopReason = "the line search found no lower energy";
      break;
    }
    x = trial;
    e = energy.energy(x, g);
    if (options.onStep) options.onStep(result.iterations, g.norm() / energy.pressureForce(x).norm(), alpha, tau);
    tau = alpha == 1.0 ? std::max(0.25 * tau, kTauMin) : 2 * tau;
  }
  result.energy = e;
  result.volume = energy.volume(x);
  const std::array<int, 3> states = energy.clothStates(x);
  result.tautTriangles = states[0], result.wrinkledTriangles = states[1], result.slackTriangles = states[2];
  result.positions.resize(surface.numVertices());
  for (int v = 0; v < surface.numVertices(); ++v) result.positions[v] = x.segment<3>(3 * v);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace plush
