#include "Shapes.h"

#include "mesh/MeshRepair.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>

namespace plush::shapes {

TriMesh icosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  for (const auto& p : std::vector<Eigen::Vector3d>{
           {-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    m.positions.push_back(p.normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return midpoint[key] = m.numVertices() - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : m.triangles) {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles.swap(next);
  }
  for (auto& p : m.positions) p *= radius;
  return m;
}

TriMesh ellipsoid(int level, double a, double b, double c) {
  TriMesh m = icosphere(level, 1.0);
  for (auto& p : m.positions) p = Eigen::Vector3d(a * p.x(), b * p.y(), c * p.z());
  return m;
}

TriMesh starShaped(const std::function<double(const Eigen::Vector3d&)>& sdf, double maxRadius,
                   double edgeLength, int level) {
  TriMesh m = icosphere(level, 1.0);
  for (auto& p : m.positions) {
    // Star-shaped about the origin: the ray leaves the region exactly once.
    double lo = 0.0, hi = maxRadius;
    for (int i = 0; i < 60; ++i) {
      const double midT = 0.5 * (lo + hi);
      (sdf(midT * p) < 0 ? lo : hi) = midT;
    }
    p = p * (0.5 * (lo + hi));
  }
  remeshIsotropic(m, edgeLength, 5);
  return m;
}

namespace {
double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double radius) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm() - radius;
}
}  // namespace

TriMesh capsule(double h, double radius, double edgeLength) {
  const Eigen::Vector3d a(0, 0, -h), b(0, 0, h);
  return starShaped([&](const Eigen::Vector3d& p) { return capsuleDistance(p, a, b, radius); },
                    2 * (h + radius), edgeLength);
}

TriMesh capsuleStar(double armLength, double radius, double edgeLength) {
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  return starShaped(
      [&](const Eigen::Vector3d& p) {
        double d = INFINITY;
        for (const auto& axis : axes)
          d = std::min(d, capsuleDistance(p, Eigen::Vector3d::Zero(), armLength * axis, radius));
        return d;
      },
      2 * (armLength + radius), edgeLength, 7);
}

TriMesh torus(double R, double r, int nu, int nv) {
  TriMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                               r * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

TriMesh uvSphere(int rings, int sectors) {
  TriMesh m;
  m.positions.emplace_back(0, 0, 1);
  for (int i = 1; i < rings; ++i) {
    const double polar = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double a = 2 * M_PI * j / sectors;
      m.positions.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
    }
  }
  m.positions.emplace_back(0, 0, -1);
  const int south = m.numVertices() - 1;
  auto id = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) {
    m.triangles.push_back({0, id(1, j), id(1, j + 1)});
    m.triangles.push_back({south, id(rings - 1, j + 1), id(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

double meanEdgeLength(const TriMesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).norm();
  return sum / (3.0 * mesh.numTriangles());
}

}  // namespace plush::shapes
