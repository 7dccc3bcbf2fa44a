#include "simulate/Bending.h"

#include <cmath>
#include <unordered_map>

namespace plush {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::vector<BendingHinge> bendingHinges(const SewnSurface& s, double rigidity) {
  std::vector<BendingHinge> hinges;
  if (rigidity <= 0) return hinges;
  // The triangle and corner of each directed edge; its twin is the other side.
  std::unordered_map<std::uint64_t, std::pair<int, int>> directed;
  directed.reserve(s.triangles.size() * 3);
  const auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
  for (int t = 0; t < s.numTriangles(); ++t)
    for (int c = 0; c < 3; ++c) directed[key(s.triangles[t][c], s.triangles[t][(c + 1) % 3])] = {t, c};
  for (int t1 = 0; t1 < s.numTriangles(); ++t1)
    for (int c1 = 0; c1 < 3; ++c1) {
      const int i = s.triangles[t1][c1], j = s.triangles[t1][(c1 + 1) % 3];
      if (i > j || s.sewnEdge[t1][c1]) continue;  // each hinge once; seams fold freely
      const auto twin = directed.find(key(j, i));
      if (twin == directed.end()) continue;
      const auto [t2, c2] = twin->second;
      if (s.sewnEdge[t2][c2]) continue;
      // Rest coordinates from each triangle's own corners: t1 holds i, j, k;
      // t2 holds j, i, l.
      const Eigen::Vector2d ri = s.rest[t1][c1], rj = s.rest[t1][(c1 + 1) % 3], rk = s.rest[t1][(c1 + 2) % 3];
      const Eigen::Vector2d rj2 = s.rest[t2][c2], ri2 = s.rest[t2][(c2 + 1) % 3], rl = s.rest[t2][(c2 + 2) % 3];
      const double length = (rj - ri).norm();
      const double area1 = 0.5 * std::fabs(cross2(rj - ri, rk - ri)), area2 = 0.5 * std::fabs(cross2(ri2 - rj2, rl - rj2));
      if (!(length > 0) || !(area1 > 0) || !(area2 > 0)) continue;
      const Eigen::Vector2d e1 = (rj - ri) / length, e2 = (rj2 - ri2).normalized();
      const double hk = 2 * area1 / length, hl = 2 * area2 / length;
      const double alongK = (rk - ri).dot(e1), alongL = (rl - ri2).dot(e2);
      // The linearised angle sum c_a w_a of out-of-plane displacements w:
      // 1/h at the far corners, and at the edge's ends what makes it blind
      // to translation and to turning about any axis in the plane.
      const double ck = 1 / hk, cl = 1 / hl, cj = -(alongK / hk + alongL / hl) / length, ci = -ck - cl - cj;
      BendingHinge h;
      h.vertex = {i, j, s.triangles[t1][(c1 + 2) % 3], s.triangles[t2][(c2 + 2) % 3]};
      h.coefficient = {ci, cj, ck, cl};
      h.weight = rigidity * length * length / (area1 + area2);
      hinges.push_back(h);
    }
  return hinges;
}

double bendingEnergy(const std::vector<BendingHinge>& hinges, const std::vector<Eigen::Vector3d>& x) {
  double e = 0;
  for (const BendingHinge& h : hinges) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) v += h.coefficient[a] * x[h.vertex[a]];
    e += 0.5 * h.weight * v.squaredNorm();
  }
  return e;
}

}  // namespace plush
