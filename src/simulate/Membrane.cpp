#include "simulate/Membrane.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace plush {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

// The relaxed energy as a function of the strain in orthonormal Voigt
// coordinates v = (E11, E22, sqrt 2 E12): value, gradient (the stress in the
// same coordinates) and Hessian.
struct Relaxed {
  double energy = 0.0;
  Eigen::Vector3d stress = Eigen::Vector3d::Zero();
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  ClothState state = ClothState::Slack;
};

// Uniaxial tension along t = (cos(theta/2), sin(theta/2)): the strain along
// t is u(theta) = m + a cos theta + b sin theta and the compliance along t is
// q(theta) = a0 + a1 cos theta + a2 cos^2 theta; the energy of that stress
// state is phi = u^2 / (2 q) where u > 0. Derivatives in theta alongside.
struct Uniaxial {
  double m, a, b, a0, a1, a2;

  double phi(double theta) const {
    const double c = std::cos(theta), u = m + a * c + b * std::sin(theta);
    return u > 0 ? u * u / (2 * (a0 + a1 * c + a2 * c * c)) : 0.0;
  }

  // phi' and phi'' (where u > 0).
  void derivatives(double theta, double& d1, double& d2) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double u = m + a * c + b * s, u1 = -a * s + b * c, u2 = -a * c - b * s;
    const double q = a0 + a1 * c + a2 * c * c, q1 = -(a1 + 2 * a2 * c) * s, q2 = -a1 * c - 2 * a2 * (c * c - s * s);
    d1 = u * u1 / q - u * u * q1 / (2 * q * q);
    d2 = (u1 * u1 + u * u2) / q - 2 * u * u1 * q1 / (q * q) - u * u * q2 / (2 * q * q) + u * u * q1 * q1 / (q * q * q);
  }
};

// The direction of the one tension of a wrinkled triangle: the largest phi.
// The strain along t is positive only within `halfWidth` of the largest
// principal strain's direction `centre`, so phi is searched there: sampled,
// bracketed by golden sections, polished by Newton steps on phi'.
double tensionAngle(const Uniaxial& f, double centre, double halfWidth) {
  constexpr int kSamples = 16;
  const double step = 2 * halfWidth / kSamples;
  int best = kSamples / 2;
  double bestPhi = -1;
  for (int k = 1; k < kSamples; ++k)
    if (const double p = f.phi(centre - halfWidth + k * step); p > bestPhi) bestPhi = p, best = k;
  double lo = centre - halfWidth + (best - 1) * step, hi = centre - halfWidth + (best + 1) * step;
  constexpr double kGolden = 0.6180339887498949;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f.phi(x1), f2 = f.phi(x2);
  for (int it = 0; it < 20; ++it) {
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + kGolden * (hi - lo), f2 = f.phi(x2);
    } else {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - kGolden * (hi - lo), f1 = f.phi(x1);
    }
  }
  double theta = 0.5 * (lo + hi);
  for (int it = 0; it < 4; ++it) {
    double d1 = 0, d2 = 0;
    f.derivatives(theta, d1, d2);
    if (!(d2 < 0)) break;
    const double next = theta - d1 / d2;
    if (next < lo || next > hi || std::fabs(next - theta) < 1e-15) break;
    theta = next;
  }
  return theta;
}

Relaxed relax(const Eigen::Matrix2d& E, const MembraneModuli& k, bool wantHessian) {
  Relaxed r;
  const double s11 = k.along * E(0, 0), s22 = k.across * E(1, 1), s12 = 2 * k.shear * E(0, 1);
  if (s11 >= 0 && s22 >= 0 && s11 * s22 >= s12 * s12) {
    r.state = ClothState::Taut;
    r.energy = 0.5 * (k.along * E(0, 0) * E(0, 0) + k.across * E(1, 1) * E(1, 1)) + 2 * k.shear * E(0, 1) * E(0, 1);
    r.stress = Eigen::Vector3d(s11, s22, kSqrt2 * s12);
    if (wantHessian) r.hessian.diagonal() = Eigen::Vector3d(k.along, k.across, 2 * k.shear);
    return r;
  }
  const double m = 0.5 * (E(0, 0) + E(1, 1)), a = 0.5 * (E(0, 0) - E(1, 1)), b = E(0, 1);
  const double spread = std::hypot(a, b);
  if (m + spread <= 0) return r;  // no direction is stretched: slack
  const Uniaxial f{m, a, b, 0.25 * (1 / k.along + 1 / k.across + 1 / k.shear), 0.5 * (1 / k.along - 1 / k.across),
                   0.25 * (1 / k.along + 1 / k.across - 1 / k.shear)};
  // Not taut, so E is not positive semidefinite (m < spread): the strain
  // along t = (cos theta/2, sin theta/2) is m + spread cos(theta - centre).
  const double theta = tensionAngle(f, std::atan2(b, a), std::acos(std::clamp(-m / spread, -1.0, 1.0)));
  const double c = std::cos(theta), s = std::sin(theta);
  const double u = m + a * c + b * s, q = f.a0 + f.a1 * c + f.a2 * c * c;
  if (!(u > 0)) return r;
  r.state = ClothState::Wrinkled;
  r.energy = u * u / (2 * q);
  // d u / d v: the strain along t, t t^T in Voigt coordinates.
  const Eigen::Vector3d du(0.5 * (1 + c), 0.5 * (1 - c), kSqrt2 * 0.5 * s);
  r.stress = (u / q) * du;
  if (wantHessian) {
    // W_rel = max over theta of phi(theta; v): its Hessian is phi's in v at
    // the best theta, plus the (positive) term from theta following v.
    r.hessian = du * du.transpose() / q;
    const double u1 = -a * s + b * c, q1 = -(f.a1 + 2 * f.a2 * c) * s;
    double d1 = 0, d2 = 0;
    f.derivatives(theta, d1, d2);
    if (d2 < -1e-300) {
      const Eigen::Vector3d du1(-0.5 * s, 0.5 * s, kSqrt2 * 0.5 * c);
      const Eigen::Vector3d g = (u1 / q - u * q1 / (q * q)) * du + (u / q) * du1;
      r.hessian -= g * g.transpose() / d2;
    }
  }
  return r;
}

}  // namespace

MembraneElement membraneElement(const std::array<Eigen::Vector2d, 3>& rest) {
  Eigen::Matrix2d edges;
  edges.col(0) = rest[1] - rest[0];
  edges.col(1) = rest[2] - rest[0];
  MembraneElement e;
  e.area = 0.5 * std::fabs(edges.determinant());
  e.restInverse = edges.inverse();
  return e;
}

Eigen::Matrix2d greenStrain(const MembraneElement& element, const std::array<Eigen::Vector3d, 3>& x) {
  Eigen::Matrix<double, 3, 2> edges;
  edges.col(0) = x[1] - x[0];
  edges.col(1) = x[2] - x[0];
  const Eigen::Matrix<double, 3, 2> F = edges * element.restInverse;
  return 0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity());
}

double membraneEnergy(const MembraneElement& element, const MembraneModuli& moduli,
                      const std::array<Eigen::Vector3d, 3>& x, Eigen::Matrix<double, 9, 1>* gradient,
                      Eigen::Matrix<double, 9, 9>* hessian, ClothState* state) {
  Eigen::Matrix<double, 3, 2> edges;
  edges.col(0) = x[1] - x[0];
  edges.col(1) = x[2] - x[0];
  const Eigen::Matrix<double, 3, 2> F = edges * element.restInverse;
  const Eigen::Matrix2d E = 0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity());
  const Relaxed r = relax(E, moduli, hessian != nullptr);
  if (state) *state = r.state;
  if (!gradient && !hessian) return element.area * r.energy;
  // Shape gradients: F = sum over corners of x_a b_a^T.
  std::array<Eigen::Vector2d, 3> bshape;
  bshape[1] = element.restInverse.row(0).transpose();
  bshape[2] = element.restInverse.row(1).transpose();
  bshape[0] = -bshape[1] - bshape[2];
  // J: d v / d x, 3 x 9.
  Eigen::Matrix<double, 3, 9> J;
  const Eigen::Vector3d f1 = F.col(0), f2 = F.col(1);
  for (int c = 0; c < 3; ++c) {
    J.block<1, 3>(0, 3 * c) = bshape[c].x() * f1.transpose();
    J.block<1, 3>(1, 3 * c) = bshape[c].y() * f2.transpose();
    J.block<1, 3>(2, 3 * c) = (bshape[c].y() * f1.transpose() + bshape[c].x() * f2.transpose()) / kSqrt2;
  }
  if (gradient) *gradient = element.area * J.transpose() * r.stress;
  if (hessian) {
    *hessian = element.area * J.transpose() * r.hessian * J;
    Eigen::Matrix2d P;
    P << r.stress[0], r.stress[2] / kSqrt2, r.stress[2] / kSqrt2, r.stress[1];
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        hessian->block<3, 3>(3 * c, 3 * d).diagonal().array() += element.area * bshape[c].dot(P * bshape[d]);
  }
  return element.area * r.energy;
}

}  // namespace plush
