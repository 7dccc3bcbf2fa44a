#include "Shapes.h"

#include "mesh/Primitives.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>

namespace plush::shapes {

TriMesh icosphere(int level, double radius) { return plush::icosphere(level, radius); }

TriMesh ellipsoid(int level, double a, double b, double c) {
  TriMesh m = icosphere(level, 1.0);
  for (auto& p : m.positions) p = Eigen::Vector3d(a * p.x(), b * p.y(), c * p.z());
  return m;
}

TriMesh starShaped(const std::function<double(const Eigen::Vector3d&)>& sdf, double maxRadius,
                   double edgeLength, int level) {
  return starShapedSurface(sdf, maxRadius, edgeLength, level);
}


TriMesh capsule(double h, double radius, double edgeLength) {
  const Eigen::Vector3d a(0, 0, -h), b(0, 0, h);
  return starShaped([&](const Eigen::Vector3d& p) { return capsuleDistance(p, a, b, radius); },
                    2 * (h + radius), edgeLength);
}

TriMesh can(double h, double radius, double edgeLength) {
  return starShaped(
      [&](const Eigen::Vector3d& p) {
        const Eigen::Vector2d q(p.head<2>().norm() - radius, std::abs(p.z()) - h);
        return std::min(q.maxCoeff(), 0.0) + q.cwiseMax(0.0).norm();
      },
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

TriMesh openTube(double radius, double height, int nu, int nv, double sweep) {
  TriMesh m;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double a = sweep * i / nu;
      m.positions.emplace_back(radius * std::cos(a), radius * std::sin(a), height * j / nv);
    }
  auto id = [&](int i, int j) { return i * (nv + 1) + j; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

Patch facesWhere(const TriMesh& mesh, const std::function<bool(const Eigen::Vector3d&)>& keep) {
  std::vector<int> faces;
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (keep(triangleCentroid(mesh, f))) faces.push_back(f);
  return extractPatch(mesh, faces);
}

double meanEdgeLength(const TriMesh& mesh) { return plush::meanEdgeLength(mesh); }

}  // namespace plush::shapes
