#include "flatten/MassSpringFlattening.h"

#include "flatten/Distortion.h"
#include "flatten/SpringLevels.h"
#include "mesh/Errors.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>

namespace plush {

namespace {

using springs::Level;
using springs::signedArea;
using springs::Vec2;

constexpr double kBoundaryTolerance = 1e-5;  // relative boundary length error the Lagrangian aims at (finest level)
constexpr double kCoarseBoundaryTolerance = 1e-3;
constexpr double kCoarseTolerance = 1e-5;    // coarse levels only give the finer one its start
constexpr int kSmoothing = 3;                // Gauss-Seidel sweeps after each prolongation
constexpr int kAnderson = 5;                 // past steps the acceleration combines
constexpr double kBarrierRatio = 0.5;        // triangles keeping less of their area than this are pushed back

// The barrier of a triangle keeping r = A2D / A3D of its rest area: zero
// down to kBarrierRatio, then (ln r / r0)^2, infinite at r = 0; convex in r.
// Springs alone can lower their energy by squeezing triangles flat where the
// piece has too much area for the plane (the middle of a hemisphere, with its
// rim held at its length), and a merely flip-free minimum is then a crumple of
// near-degenerate triangles where vertex moves get stuck; the barrier keeps
// the minimum inside, and is zero wherever no triangle loses half its area.
struct Barrier {
  double value, slope, curvature;  // phi, dphi/dr, d2phi/dr2
};

Barrier barrier(double r) {
  if (r >= kBarrierRatio) return {0, 0, 0};
  if (!(r > 0)) return {std::numeric_limits<double>::infinity(), 0, 0};
  const double l = std::log(r / kBarrierRatio);
  return {l * l, 2 * l / r, 2 * (1 - l) / (r * r)};
}

double energy(const Level& level, const std::vector<Vec2>& x, const std::vector<double>& rest) {
  double e = 0;
  for (int s = 0; s < static_cast<int>(rest.size()); ++s) {
    const double d = (x[level.springA[s]] - x[level.springB[s]]).norm() - rest[s];
    e += level.weight[s] * d * d;
  }
  for (int f = 0; f < static_cast<int>(level.triangles.size()); ++f) {
    const auto& t = level.triangles[f];
    e += level.barrierWeight[f] * barrier(signedArea(x[t[0]], x[t[1]], x[t[2]]) / level.restArea[f]).value;
  }
  return e;
}

// The energy terms that involve vertex v, with v at p.
double localEnergy(const Level& level, const std::vector<Vec2>& x, const std::vector<double>& rest, int v,
                   const Vec2& p) {
  double e = 0;
  for (int i = level.adjOffset[v]; i < level.adjOffset[v + 1]; ++i) {
    const int s = level.adjSpring[i];
    const double d = (p - x[level.adjVertex[i]]).norm() - rest[s];
    e += level.weight[s] * d * d;
  }
  for (int i = level.triOffset[v]; i < level.triOffset[v + 1]; ++i) {
    const int f = level.triIndex[i];
    const auto& t = level.triangles[f];
    const double area = signedArea(t[0] == v ? p : x[t[0]], t[1] == v ? p : x[t[1]], t[2] == v ? p : x[t[2]]);
    e += level.barrierWeight[f] * barrier(area / level.restArea[f]).value;
  }
  return e;
}

// d(A2D / A3D) / dx for corner k of triangle f.
Vec2 areaGradient(const Level& level, const std::vector<Vec2>& x, int f, int k) {
  const auto& t = level.triangles[f];
  const Vec2 &u = x[t[(k + 1) % 3]], &w = x[t[(k + 2) % 3]];
  return 0.5 * Vec2(u.y() - w.y(), w.x() - u.x()) / level.restArea[f];
}

// One Gauss-Seidel sweep, the fallback where the global step is blocked by
// the barrier: each vertex takes a Newton step on its own terms with its
// springs replaced by the quadratic upper bound below, halved until the
// energy drops. Without the barrier the step goes to the bound's minimum.
void sweep(const Level& level, std::vector<Vec2>& x, const std::vector<double>& rest) {
  for (int v = 0; v < level.size(); ++v) {
    Vec2 sum = Vec2::Zero();
    double weights = 0;
    for (int i = level.adjOffset[v]; i < level.adjOffset[v + 1]; ++i) {
      const int j = level.adjVertex[i], s = level.adjSpring[i];
      const Vec2 diff = x[v] - x[j];
      const double len = diff.norm();
      sum += level.weight[s] * (len > 0 ? Vec2(x[j] + rest[s] / len * diff) : x[j]);
      weights += level.weight[s];
    }
    if (!(weights > 0)) continue;
    Vec2 gradient = 2 * weights * x[v] - 2 * sum;
    Eigen::Matrix2d hessian = 2 * weights * Eigen::Matrix2d::Identity();
    for (int i = level.triOffset[v]; i < level.triOffset[v + 1]; ++i) {
      const int f = level.triIndex[i];
      const auto& t = level.triangles[f];
      const Barrier b = barrier(signedArea(x[t[0]], x[t[1]], x[t[2]]) / level.restArea[f]);
      if (b.curvature == 0) continue;
      const Vec2 dr = areaGradient(level, x, f, t[0] == v ? 0 : t[1] == v ? 1 : 2);
      gradient += level.barrierWeight[f] * b.slope * dr;
      hessian += level.barrierWeight[f] * b.curvature * dr * dr.transpose();
    }
    Vec2 step = -hessian.inverse() * gradient;
    if (!step.allFinite() || step.squaredNorm() == 0) continue;
    const double e0 = localEnergy(level, x, rest, v, x[v]);
    for (int tries = 0; tries < 8; ++tries, step *= 0.5)
      if (localEnergy(level, x, rest, v, x[v] + step) < e0) {
        x[v] += step;
        break;
      }
  }
}

double maxBoundaryError(const Level& level, const std::vector<Vec2>& x) {
  double worst = 0;
  for (int s : level.boundarySprings)
    worst = std::max(worst, std::abs((x[level.springA[s]] - x[level.springB[s]]).norm() / level.rest[s] - 1.0));
  return worst;
}

void gradient(const Level& level, const std::vector<Vec2>& x, const std::vector<double>& rest, Eigen::MatrixXd& g) {
  g.setZero(level.size(), 2);
  for (int s = 0; s < static_cast<int>(rest.size()); ++s) {
    const int a = level.springA[s], b = level.springB[s];
    const Vec2 diff = x[a] - x[b];
    const double len = diff.norm();
    if (!(len > 0)) continue;
    const Eigen::RowVector2d f = 2 * level.weight[s] * (len - rest[s]) / len * diff.transpose();
    g.row(a) += f;
    g.row(b) -= f;
  }
  for (int f = 0; f < static_cast<int>(level.triangles.size()); ++f) {
    const auto& t = level.triangles[f];
    const Barrier b = barrier(signedArea(x[t[0]], x[t[1]], x[t[2]]) / level.restArea[f]);
    if (b.slope == 0) continue;
    for (int k = 0; k < 3; ++k) g.row(t[k]) += level.barrierWeight[f] * b.slope * areaGradient(level, x, f, k).transpose();
  }
}

struct RelaxGoal {
  int maxIterations;
  double tolerance;          // stop when an iteration lowers the energy by less than this, relatively
  double boundaryTolerance;  // ... and every boundary spring is this close to its rest length
  int extraIterations;       // allowed past maxIterations while the boundary is off by more than 1e-4
};

// Relaxes one level. Returns the iterations made.
//
// Each iteration is a gradient step preconditioned by the springs' weighted
// Laplacian, factorised once: for springs alone it is the global step of Liu
// et al. 2013 (the exact minimum of the upper bound (|x_i - x_j| - L)^2 <=
// |x_i - x_j - L d|^2 with every spring's current direction d), so at full
// length it lowers the energy and treats all wavelengths alike; Anderson
// acceleration (Peng et al. 2018) combines the last steps, kept only where it
// beats the plain step, since the stiff boundary makes the plain iteration
// converge slowly. When the barrier makes the full step raise the energy, the
// step is halved until it does not and a Gauss-Seidel sweep follows. Every
// accepted move lowers the energy, and the barrier is infinite at zero area,
// so no triangle flips.
//
// Boundary lengths: augmented Lagrangian. k/L (l - L)^2 + lambda (l - L) is a
// spring of rest length L - lambda L / 2k, so each multiplier update, made
// when the energy has settled, shifts the boundary springs' rest lengths by
// their remaining error.
int relax(const Level& level, std::vector<Vec2>& x, RelaxGoal goal) {
  const int n = level.size();
  const int m = static_cast<int>(level.rest.size());
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  for (int s = 0; s < m; ++s) {
    const int a = level.springA[s], b = level.springB[s];
    const double w = 2 * level.weight[s];
    entries.emplace_back(a, b, -w);
    entries.emplace_back(b, a, -w);
    diagonal[a] += w, diagonal[b] += w;
  }
  // A tiny proximal term takes the translations out of the null space.
  for (int v = 0; v < n; ++v) entries.emplace_back(v, v, diagonal[v] * (1 + 1e-8));
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
    throw SolverFailure("mass-spring flattening: the spring Laplacian could not be factorised");

  std::vector<double> rest = level.rest;
  double scale = 0;  // sum k L: E / scale is a mean squared strain
  for (int s = 0; s < m; ++s) scale += level.weight[s] * rest[s] * rest[s];
  auto flat = [n](const std::vector<Vec2>& p) {
    Eigen::VectorXd out(2 * n);
    for (int v = 0; v < n; ++v) out.segment<2>(2 * v) = p[v];
    return out;
  };
  std::vector<Eigen::VectorXd> pastX, pastG;  // iterates and their full steps' ends, newest last
  std::vector<Vec2> candidate(n);
  Eigen::MatrixXd g;
  double previous = energy(level, x, rest);
  int iterations = 0, limit = goal.maxIterations;
  for (;;) {
    if (iterations >= limit) {
      if (limit > goal.maxIterations || goal.extraIterations == 0 || maxBoundaryError(level, x) <= 1e-4) break;
      limit += goal.extraIterations;
      goal.tolerance = std::max(goal.tolerance, kCoarseTolerance);
    }
    ++iterations;
    gradient(level, x, rest, g);
    const Eigen::MatrixXd step = -solver.solve(g);
    for (int v = 0; v < n; ++v) candidate[v] = x[v] + step.row(v).transpose();
    double e = energy(level, candidate, rest);
    if (e < previous) {
      pastX.push_back(flat(x));
      pastG.push_back(flat(candidate));
      if (static_cast<int>(pastX.size()) > kAnderson + 1) pastX.erase(pastX.begin()), pastG.erase(pastG.begin());
      x.swap(candidate);
      const int k = static_cast<int>(pastX.size()) - 1;
      if (k >= 1) {
        // Mix the past steps to cancel the newest residual G(x) - x in least squares.
        Eigen::MatrixXd df(2 * n, k), dg(2 * n, k);
        for (int j = 0; j < k; ++j) {
          df.col(j) = (pastG[j + 1] - pastX[j + 1]) - (pastG[j] - pastX[j]);
          dg.col(j) = pastG[j + 1] - pastG[j];
        }
        const Eigen::VectorXd theta = df.colPivHouseholderQr().solve(pastG[k] - pastX[k]);
        const Eigen::VectorXd mixed = pastG[k] - dg * theta;
        for (int v = 0; v < n; ++v) candidate[v] = mixed.segment<2>(2 * v);
        const double em = mixed.allFinite() ? energy(level, candidate, rest) : std::numeric_limits<double>::infinity();
        if (em < e) {
          x.swap(candidate);
          e = em;
        } else {
          pastX.erase(pastX.begin(), pastX.end() - 1);
          pastG.erase(pastG.begin(), pastG.end() - 1);
        }
      }
    } else {
      pastX.clear(), pastG.clear();
      e = previous;
      double t = 0.5;
      for (int tries = 0; tries < 12; ++tries, t *= 0.5) {
        for (int v = 0; v < n; ++v) candidate[v] = x[v] + t * step.row(v).transpose();
        const double ec = energy(level, candidate, rest);
        if (ec < previous) {
          x.swap(candidate);
          e = ec;
          break;
        }
      }
      sweep(level, x, rest);
      e = energy(level, x, rest);
    }
    if (previous - e < goal.tolerance * previous || e < 1e-18 * scale) {
      if (maxBoundaryError(level, x) <= goal.boundaryTolerance) break;
      pastX.clear(), pastG.clear();
      for (int s : level.boundarySprings)
        rest[s] -= (x[level.springA[s]] - x[level.springB[s]]).norm() - level.rest[s];
      e = energy(level, x, rest);
    }
    previous = e;
  }
  return iterations;
}

// The coarse level's result carried into the finer level (see springs::Step); where
// that flips a triangle its vertices keep less of the displacement, until
// none flips; kept only as far as it lowers the finer level's energy.
std::vector<Vec2> prolong(const Level& fine, const std::vector<Vec2>& fineStart, const std::vector<Vec2>& coarseX) {
  std::vector<Vec2> x(fine.size());
  for (int i = 0; i < static_cast<int>(coarseX.size()); ++i) x[fine.coarseToHere[i]] = coarseX[i];
  for (auto it = fine.steps.rbegin(); it != fine.steps.rend(); ++it) {
    const auto& t = it->t;
    if (it->boundary) {
      // As complex numbers: z -> x_p + (z - s_p) (x_q - x_p) / (s_q - s_p).
      auto c = [](const Vec2& p) { return std::complex<double>(p.x(), p.y()); };
      const std::complex<double> z = c(x[t[0]]) + (c(fineStart[it->v]) - c(fineStart[t[0]])) *
                                                      (c(x[t[1]]) - c(x[t[0]])) / (c(fineStart[t[1]]) - c(fineStart[t[0]]));
      x[it->v] = Vec2(z.real(), z.imag());
    } else {
      x[it->v] = it->w[0] * x[t[0]] + it->w[1] * x[t[1]] + it->w[2] * x[t[2]];
    }
  }
  std::vector<Vec2> d(fine.size());
  for (int v = 0; v < fine.size(); ++v) d[v] = x[v] - fineStart[v];
  for (int round = 0; round < 40; ++round) {
    std::vector<char> mark(fine.size(), 0);
    bool flipped = false;
    for (const auto& t : fine.triangles)
      if (!(signedArea(x[t[0]], x[t[1]], x[t[2]]) > 0)) {
        flipped = true;
        for (int v : t) mark[v] = 1;
      }
    if (!flipped) break;
    for (int v = 0; v < fine.size(); ++v)
      if (mark[v]) {
        d[v] = round < 30 ? Vec2(0.5 * d[v]) : Vec2::Zero();
        x[v] = fineStart[v] + d[v];
      }
  }
  // A few sweeps take out what the interpolation got wrong on the fine scale.
  const double startEnergy = energy(fine, fineStart, fine.rest);
  for (double s : {1.0, 0.5, 0.25}) {
    for (int v = 0; v < fine.size(); ++v) x[v] = fineStart[v] + s * d[v];
    for (int k = 0; k < kSmoothing; ++k) sweep(fine, x, fine.rest);
    if (energy(fine, x, fine.rest) < startEnergy) return x;
  }
  return fineStart;
}

void check(bool ok, const std::string& message) {
  if (!ok) throw InvalidInput("mass-spring flattening: " + message);
}

}  // namespace

MassSpringFlattening flattenMassSpring(const TriMesh& disk, const std::vector<int>& loop,
                                       const std::vector<Vec2>& start, const Eigen::VectorXd& boundaryLengths,
                                       const MassSpringOptions& options) {
  const int n = disk.numVertices();
  const int nb = static_cast<int>(loop.size());
  check(static_cast<int>(start.size()) == n, "the start has " + std::to_string(start.size()) +
                                                 " positions for " + std::to_string(n) + " vertices");
  check(nb >= 3, "the boundary loop has fewer than 3 vertices");
  check(boundaryLengths.size() == 0 || boundaryLengths.size() == nb,
        std::to_string(boundaryLengths.size()) + " boundary lengths for " + std::to_string(nb) + " boundary edges");
  check(options.levels >= 0 && options.maxIterationsPerLevel >= 0 && options.boundaryStiffness > 0,
        "negative levels or iterations, or a non-positive boundary stiffness");
  for (const Vec2& p : start) check(p.allFinite(), "the start has a non-finite position");
  const EdgeLength length = options.restLength ? options.restLength : EdgeLength([&disk](int a, int b) {
    return (disk.positions[a] - disk.positions[b]).norm();
  });

  // The loop must be the mesh's whole boundary, each edge in the direction of its triangle.
  std::vector<std::pair<int, int>> halfedges;
  for (const auto& t : disk.triangles)
    for (int k = 0; k < 3; ++k) {
      halfedges.emplace_back(t[k], t[(k + 1) % 3]);
      check(length(t[k], t[(k + 1) % 3]) > 0, "an edge has zero length");
    }
  std::sort(halfedges.begin(), halfedges.end());
  auto has = [&](int a, int b) { return std::binary_search(halfedges.begin(), halfedges.end(), std::make_pair(a, b)); };
  int openHalfedges = 0;
  for (const auto& [a, b] : halfedges) openHalfedges += !has(b, a);
  check(openHalfedges == nb, "the boundary loop has " + std::to_string(nb) + " edges, the mesh " +
                                 std::to_string(openHalfedges) + " boundary edges");
  for (int k = 0; k < nb; ++k) {
    const int a = loop[k], b = loop[(k + 1) % nb];
    check(a >= 0 && a < n && b >= 0 && b < n && has(a, b) && !has(b, a),
          "loop edge " + std::to_string(k) + " is not a boundary edge in the triangles' direction");
  }
  for (int f = 0; f < disk.numTriangles(); ++f) {
    const auto& t = disk.triangles[f];
    check(signedArea(start[t[0]], start[t[1]], start[t[2]]) > 0,
          "the start flips triangle " + std::to_string(f));
  }
  Eigen::VectorXd wanted(nb);
  for (int k = 0; k < nb; ++k) {
    wanted[k] = boundaryLengths.size() ? boundaryLengths[k] : length(loop[k], loop[(k + 1) % nb]);
    check(std::isfinite(wanted[k]) && wanted[k] > 0, "boundary length " + std::to_string(k) + " is not positive");
  }

  // The hierarchy, finest first.
  const std::vector<Level> levels =
      springs::springLevels(disk, loop, start, wanted, length, options.levels, options.boundaryStiffness);

  MassSpringFlattening out;
  out.levels = static_cast<int>(levels.size());
  out.energyStart = energy(levels[0], start, levels[0].rest);
  auto restrictStart = [&](const Level& level) {
    std::vector<Vec2> s(level.size());
    for (int i = 0; i < level.size(); ++i) s[i] = start[level.vertex[i]];
    return s;
  };
  // Coarsest first; each level starts from the coarser one's result.
  std::vector<Vec2> x;
  for (int l = out.levels - 1; l >= 0; --l) {
    const std::vector<Vec2> levelStart = restrictStart(levels[l]);
    x = l == out.levels - 1 ? levelStart : prolong(levels[l], levelStart, x);
    RelaxGoal goal{options.maxIterationsPerLevel, options.tolerance, kBoundaryTolerance, 0};
    if (l > 0) {
      goal.tolerance = std::max(goal.tolerance, kCoarseTolerance);
      goal.boundaryTolerance = kCoarseBoundaryTolerance;
    } else {
      // The seam lengths must hold even when the energy's budget is spent.
      goal.extraIterations = std::max(10 * options.maxIterationsPerLevel, 1000);
    }
    out.iterations += relax(levels[l], x, goal);
  }
  out.uv = std::move(x);

  const Level& finest = levels[0];
  out.energyEnd = energy(finest, out.uv, finest.rest);
  // The multipliers trade energy for exact boundary lengths; a start that
  // already has them is not given up for a worse result.
  const bool startKeepsLengths = maxBoundaryError(finest, start) <= kBoundaryTolerance;
  const bool resultKeepsLengths = maxBoundaryError(finest, out.uv) <= 1e-3;
  if (startKeepsLengths && (out.energyEnd > out.energyStart || !resultKeepsLengths)) {
    out.uv = start;
    out.energyEnd = out.energyStart;
  } else if (!resultKeepsLengths) {
    throw SolverFailure("mass-spring flattening: the boundary lengths could not be met within 0.1 %");
  }
  double change = 0, total = 0;
  for (int s = 0; s < static_cast<int>(finest.rest.size()); ++s) {
    const int a = finest.springA[s], b = finest.springB[s];
    const double l3 = length(a, b);
    change += std::abs((out.uv[a] - out.uv[b]).norm() - l3);
    total += l3;
  }
  out.deformationRate = change / total;
  const FlatteningQuality q = measureFlattening(disk, out.uv);
  out.areaChange = q.areaChange;
  out.flippedTriangles = q.flippedTriangles;
  return out;
}

}  // namespace plush
