#include "flatten/SpringLevels.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace plush::springs {
namespace {

constexpr int kAutoCoarsest = 200;   // vertices of the coarsest level (levels = 0)
constexpr int kMinLoop = 8;          // coarse boundaries keep at least this many vertices
constexpr double kBarrierWeight = 1.0;
constexpr double kMinQuality = 0.1;  // 4 sqrt3 A / sum l^2 of a coarse triangle in the start (1: equilateral)

double quality(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return s > 0 ? 4.0 * std::sqrt(3.0) * signedArea(a, b, c) / s : 0.0;
}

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

}  // namespace

std::vector<Level> springLevels(const TriMesh& disk, const std::vector<int>& loop, const std::vector<Vec2>& start,
                                const Eigen::VectorXd& wanted, const EdgeLength& length, int levels,
                                double boundaryStiffness) {
  const int n = disk.numVertices();
  Coarsening coarsening(disk, loop, start, wanted, length);
  std::vector<Level> out{coarsening.level(boundaryStiffness)};
  auto wantMore = [&] {
    if (levels > 0) return static_cast<int>(out.size()) < levels;
    return coarsening.aliveCount() > kAutoCoarsest * 5 / 4;
  };
  while (wantMore()) {
    const int before = coarsening.aliveCount();
    const int target = std::max(levels > 0 ? 20 : kAutoCoarsest, before / 4);
    std::vector<Step> steps;
    while (coarsening.aliveCount() > target) {
      const int alive = coarsening.aliveCount();
      std::vector<Step> more = coarsening.pass();
      steps.insert(steps.end(), more.begin(), more.end());
      if (alive - coarsening.aliveCount() < alive / 50 + 1) break;  // stalled
    }
    if (coarsening.aliveCount() > before * 9 / 10) break;  // too little gained for a level
    Level coarse = coarsening.level(boundaryStiffness);
    Level& fine = out.back();
    std::vector<int> local(n, -1);
    for (int i = 0; i < fine.size(); ++i) local[fine.vertex[i]] = i;
    for (int v : coarse.vertex) fine.coarseToHere.push_back(local[v]);
    for (Step& s : steps) {
      s.v = local[s.v];
      for (int& t : s.t) t = local[t];
    }
    fine.steps = std::move(steps);
    out.push_back(std::move(coarse));
  }
  return out;
}

}  // namespace plush::springs
