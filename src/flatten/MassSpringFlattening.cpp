#include "flatten/MassSpringFlattening.h"

#include "flatten/Distortion.h"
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

using Vec2 = Eigen::Vector2d;

constexpr double kBoundaryTolerance = 1e-5;  // relative boundary length error the Lagrangian aims at (finest level)
constexpr double kCoarseBoundaryTolerance = 1e-3;
constexpr double kCoarseTolerance = 1e-5;    // coarse levels only give the finer one its start
constexpr int kSmoothing = 3;                // Gauss-Seidel sweeps after each prolongation
constexpr int kAnderson = 5;                 // past steps the acceleration combines
constexpr int kAutoCoarsest = 200;           // vertices of the coarsest level (levels = 0)
constexpr int kMinLoop = 8;                  // coarse boundaries keep at least this many vertices
constexpr double kBarrierRatio = 0.5;        // triangles keeping less of their area than this are pushed back
constexpr double kBarrierWeight = 1.0;
constexpr double kMinQuality = 0.1;          // 4 sqrt3 A / sum l^2 of a coarse triangle in the start (1: equilateral)

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) { return 0.5 * cross(b - a, c - a); }

double quality(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return s > 0 ? 4.0 * std::sqrt(3.0) * signedArea(a, b, c) / s : 0.0;
}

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

void buildAdjacency(Level& level) {
  const int n = level.size();
  const int m = static_cast<int>(level.springA.size());
  level.adjOffset.assign(n + 1, 0);
  for (int s = 0; s < m; ++s) {
    ++level.adjOffset[level.springA[s] + 1];
    ++level.adjOffset[level.springB[s] + 1];
  }
  for (int v = 0; v < n; ++v) level.adjOffset[v + 1] += level.adjOffset[v];
  level.adjVertex.resize(2 * m);
  level.adjSpring.resize(2 * m);
  std::vector<int> fill(level.adjOffset.begin(), level.adjOffset.end() - 1);
  for (int s = 0; s < m; ++s) {
    const int a = level.springA[s], b = level.springB[s];
    level.adjVertex[fill[a]] = b, level.adjSpring[fill[a]++] = s;
    level.adjVertex[fill[b]] = a, level.adjSpring[fill[b]++] = s;
  }
  level.triOffset.assign(n + 1, 0);
  for (const auto& t : level.triangles)
    for (int v : t) ++level.triOffset[v + 1];
  for (int v = 0; v < n; ++v) level.triOffset[v + 1] += level.triOffset[v];
  level.triIndex.resize(level.triOffset[n]);
  fill.assign(level.triOffset.begin(), level.triOffset.end() - 1);
  for (int f = 0; f < static_cast<int>(level.triangles.size()); ++f)
    for (int v : level.triangles[f]) level.triIndex[fill[v]++] = f;
}

// The disk being coarsened, in the disk's vertex indices: triangles, the rest
// length of every edge (3D on the finest level), the boundary loop as a doubly
// linked list, and per loop edge (keyed by its first vertex) the wanted and
// 3D lengths of the fine edges it stands for.
class Coarsening {
 public:
  Coarsening(const TriMesh& disk, const std::vector<int>& loop, const std::vector<Vec2>& start,
             const Eigen::VectorXd& wanted, const EdgeLength& length)
      : disk_(disk), length_(length), start_(start), tris_(disk.triangles), triAlive_(disk.numTriangles(), 1),
        vertexTris_(disk.numVertices()), alive_(disk.numVertices(), 1), next_(disk.numVertices(), -1),
        prev_(disk.numVertices(), -1), spanWanted_(disk.numVertices(), 0.0), span3d_(disk.numVertices(), 0.0) {
    for (int f = 0; f < disk.numTriangles(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = tris_[f][k], b = tris_[f][(k + 1) % 3];
        vertexTris_[a].push_back(f);
        rest_[key(a, b)] = length(a, b);
      }
    const int nb = static_cast<int>(loop.size());
    for (int k = 0; k < nb; ++k) {
      const int a = loop[k], b = loop[(k + 1) % nb];
      next_[a] = b, prev_[b] = a;
      spanWanted_[a] = wanted[k];
      span3d_[a] = length(a, b);
    }
    loopSize_ = nb;
    aliveCount_ = disk.numVertices();
  }

  int aliveCount() const { return aliveCount_; }

  /// The current mesh as a level (springs, rest lengths, adjacency).
  Level level(double boundaryStiffness) const {
    Level out;
    std::vector<int> local(disk_.numVertices(), -1);
    for (int v = 0; v < disk_.numVertices(); ++v)
      if (alive_[v]) local[v] = out.size(), out.vertex.push_back(v);
    std::vector<std::pair<int, int>> edges;
    for (int f = 0; f < static_cast<int>(tris_.size()); ++f) {
      if (!triAlive_[f]) continue;
      const auto& t = tris_[f];
      out.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
      // The area of the rest triangle (Heron), and a weight in the springs' units: a length.
      const double a = rest(t[0], t[1]), b = rest(t[1], t[2]), c = rest(t[2], t[0]);
      const double h = (a + b + c) / 2, squared = h * (h - a) * (h - b) * (h - c);
      out.restArea.push_back(std::max(std::sqrt(std::max(squared, 0.0)), 1e-6 * std::max({a, b, c}) * std::max({a, b, c})));
      out.barrierWeight.push_back(kBarrierWeight * (a + b + c) / 3);
      for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(t[k], t[(k + 1) % 3]));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const auto& [a, b] : edges) {
      double length = rest(a, b), k = 1.0;
      const int first = next_[a] == b ? a : next_[b] == a ? b : -1;
      if (first >= 0) {
        // A coarse boundary edge stands for a run of fine ones: its rest
        // length, scaled by their wanted over their 3D length.
        length *= spanWanted_[first] / span3d_[first];
        k = boundaryStiffness;
        out.boundarySprings.push_back(static_cast<int>(out.springA.size()));
      }
      out.springA.push_back(local[a]);
      out.springB.push_back(local[b]);
      out.rest.push_back(length);
      out.weight.push_back(k / length);
    }
    buildAdjacency(out);
    return out;
  }

  /// One pass of independent collapses, shortest edges first; the removals, in order.
  std::vector<Step> pass() {
    std::vector<std::pair<double, int>> order;
    for (int v = 0; v < disk_.numVertices(); ++v) {
      if (!alive_[v]) continue;
      double shortest = std::numeric_limits<double>::infinity();
      for (int u : neighbours(v)) shortest = std::min(shortest, length_(u, v));
      order.emplace_back(shortest, v);
    }
    std::sort(order.begin(), order.end());
    std::vector<char> blocked(disk_.numVertices(), 0);
    std::vector<Step> steps;
    for (const auto& entry : order) {
      const int v = entry.second;
      if (blocked[v]) continue;
      const std::vector<int> ring = neighbours(v);
      std::vector<int> targets;
      if (next_[v] >= 0) {
        if (loopSize_ > kMinLoop) targets = {prev_[v], next_[v]};
      } else {
        targets = ring;
      }
      int best = -1;
      double bestQuality = kMinQuality;
      for (int u : targets) {
        const double q = collapseQuality(v, u);
        if (q >= bestQuality) best = u, bestQuality = q;
      }
      if (best < 0) continue;
      steps.push_back(collapse(v, best));
      // Independent set: the ring stays, so every removal's fan survives the pass.
      blocked[v] = 1;
      for (int u : ring) blocked[u] = 1;
    }
    return steps;
  }

 private:
  std::vector<int> neighbours(int v) const {
    std::vector<int> out;
    for (int f : vertexTris_[v])
      for (int u : tris_[f])
        if (u != v) out.push_back(u);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  bool onBoundary(int v) const { return next_[v] >= 0; }

  long long key(int a, int b) const {
    return static_cast<long long>(std::min(a, b)) * disk_.numVertices() + std::max(a, b);
  }
  double rest(int a, int b) const { return rest_.at(key(a, b)); }

  // Rest lengths of the edges u-w that collapsing v into u creates: the
  // distances in v's one-ring unfolded with its rest angles (scaled to 2 pi
  // inside), so coarse springs measure along the surface, not across it by
  // the 3D chord, and a jagged boundary keeps its teeth's angles.
  void restLengthsOfCollapse(int v, int u) {
    std::vector<std::pair<int, int>> fan;  // (a, b) for each triangle (v, a, b), counter-clockwise
    for (int f : vertexTris_[v]) {
      const auto& t = tris_[f];
      const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      fan.emplace_back(t[(k + 1) % 3], t[(k + 2) % 3]);
    }
    auto angle = [&](int a, int b) {
      const double la = rest(v, a), lb = rest(v, b), lab = rest(a, b);
      return std::acos(std::clamp((la * la + lb * lb - lab * lab) / (2 * la * lb), -1.0, 1.0));
    };
    double total = 0;
    for (const auto& [a, b] : fan) total += angle(a, b);
    const double scale = onBoundary(v) ? 1.0 : 2 * M_PI / total;
    std::unordered_map<int, Vec2> place;
    int a = onBoundary(v) ? next_[v] : fan[0].first;
    double phi = 0;
    for (std::size_t i = 0; i <= fan.size(); ++i) {
      place[a] = rest(v, a) * Vec2(std::cos(phi), std::sin(phi));
      const auto it = std::find_if(fan.begin(), fan.end(), [&](const std::pair<int, int>& e) { return e.first == a; });
      if (it == fan.end()) break;
      phi += scale * angle(it->first, it->second);
      a = it->second;
    }
    for (const auto& [w, pw] : place)
      if (w != u && !rest_.count(key(u, w))) rest_[key(u, w)] = (pw - place.at(u)).norm();
  }

  /// Smallest quality of the triangles that collapsing v into u leaves in the
  /// start, or -1 when the collapse would change the topology or flip one.
  double collapseQuality(int v, int u) const {
    const bool boundaryEdge = next_[v] == u || next_[u] == v;
    if (onBoundary(v) && onBoundary(u) && !boundaryEdge) return -1;  // would pinch the disk
    // Link condition: the common neighbours are exactly the edge's opposite vertices.
    const std::vector<int> nv = neighbours(v), nu = neighbours(u);
    std::vector<int> common;
    std::set_intersection(nv.begin(), nv.end(), nu.begin(), nu.end(), std::back_inserter(common));
    int shared = 0;
    for (int f : vertexTris_[v]) shared += std::count(tris_[f].begin(), tris_[f].end(), u) > 0;
    if (static_cast<int>(common.size()) != shared || shared != (boundaryEdge ? 1 : 2)) return -1;
    if (static_cast<int>(vertexTris_[v].size()) <= shared) return -1;  // an ear: no fan left to interpolate in
    double worst = 1.0;
    for (int f : vertexTris_[v]) {
      std::array<int, 3> t = tris_[f];
      if (std::count(t.begin(), t.end(), u)) continue;
      std::replace(t.begin(), t.end(), v, u);
      worst = std::min(worst, quality(start_[t[0]], start_[t[1]], start_[t[2]]));
    }
    return worst;
  }

  Step collapse(int v, int u) {
    restLengthsOfCollapse(v, u);
    Step step{v, {u, u, u}, Eigen::Vector3d(1, 0, 0)};
    double bestInside = -std::numeric_limits<double>::infinity();
    for (int f : vertexTris_[v]) {
      auto& t = tris_[f];
      if (std::count(t.begin(), t.end(), u)) {
        triAlive_[f] = 0;
        for (int w : t)
          if (w != v) vertexTris_[w].erase(std::find(vertexTris_[w].begin(), vertexTris_[w].end(), f));
        continue;
      }
      std::replace(t.begin(), t.end(), v, u);
      vertexTris_[u].push_back(f);
      // Barycentric coordinates of v in the new triangle; keep the one v is most inside.
      const Vec2 &a = start_[t[0]], &b = start_[t[1]], &c = start_[t[2]], &p = start_[v];
      const double area = signedArea(a, b, c);
      const Eigen::Vector3d w(signedArea(p, b, c) / area, signedArea(a, p, c) / area, signedArea(a, b, p) / area);
      if (w.minCoeff() > bestInside) bestInside = w.minCoeff(), step.t = t, step.w = w;
    }
    vertexTris_[v].clear();
    alive_[v] = 0;
    --aliveCount_;
    if (onBoundary(v)) {
      // The loop edge prev -> next now stands for both fine runs.
      const int p = prev_[v], q = next_[v];
      step.t = {p, q, q};
      step.boundary = true;
      spanWanted_[p] += spanWanted_[v];
      span3d_[p] += span3d_[v];
      next_[p] = q, prev_[q] = p;
      next_[v] = prev_[v] = -1;
      --loopSize_;
    }
    return step;
  }

  const TriMesh& disk_;
  const EdgeLength& length_;
  const std::vector<Vec2>& start_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<char> triAlive_;
  std::vector<std::vector<int>> vertexTris_;
  std::vector<char> alive_;
  std::vector<int> next_, prev_;
  std::vector<double> spanWanted_, span3d_;
  std::unordered_map<long long, double> rest_;  // per edge (key)
  int loopSize_ = 0, aliveCount_ = 0;
};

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

// The coarse level's result carried into the finer level (see Step); where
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
  Coarsening coarsening(disk, loop, start, wanted, length);
  std::vector<Level> levels{coarsening.level(options.boundaryStiffness)};
  auto wantMore = [&] {
    if (options.levels > 0) return static_cast<int>(levels.size()) < options.levels;
    return coarsening.aliveCount() > kAutoCoarsest * 5 / 4;
  };
  while (wantMore()) {
    const int before = coarsening.aliveCount();
    const int target = std::max(options.levels > 0 ? 20 : kAutoCoarsest, before / 4);
    std::vector<Step> steps;
    while (coarsening.aliveCount() > target) {
      const int alive = coarsening.aliveCount();
      std::vector<Step> more = coarsening.pass();
      steps.insert(steps.end(), more.begin(), more.end());
      if (alive - coarsening.aliveCount() < alive / 50 + 1) break;  // stalled
    }
    if (coarsening.aliveCount() > before * 9 / 10) break;  // too little gained for a level
    Level coarse = coarsening.level(options.boundaryStiffness);
    Level& fine = levels.back();
    std::vector<int> local(n, -1);
    for (int i = 0; i < fine.size(); ++i) local[fine.vertex[i]] = i;
    for (int v : coarse.vertex) fine.coarseToHere.push_back(local[v]);
    for (Step& s : steps) {
      s.v = local[s.v];
      for (int& t : s.t) t = local[t];
    }
    fine.steps = std::move(steps);
    levels.push_back(std::move(coarse));
  }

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
