#include "fields/Laplacian.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace plush {
namespace {

// Cotangents blow up on needle triangles; the clamp keeps the matrix usable
// (the checks already refuse exactly degenerate faces).
constexpr double kMaxCot = 1e5;

double cotangent(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return cornerCotangent(u.cross(v).norm(), u.dot(v));
}

double angle(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

double cornerCotangent(double sine, double cosine) {
  if (sine <= 0.0) return cosine >= 0 ? kMaxCot : -kMaxCot;
  return std::clamp(cosine / sine, -kMaxCot, kMaxCot);
}

SparseMatrix cotanStiffness(const TriMesh& mesh) {
  const int n = mesh.numVertices();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(mesh.triangles.size() * 12);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      // The corner opposite edge ij is o.
      const double w = 0.5 * cotangent(mesh.positions[i] - mesh.positions[o],
                                       mesh.positions[j] - mesh.positions[o]);
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  SparseMatrix c(n, n);
  c.setFromTriplets(entries.begin(), entries.end());
  return c;
}

Eigen::VectorXd vertexAreas(const TriMesh& mesh) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.numVertices());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& p0 = mesh.positions[t[0]];
    const Eigen::Vector3d& p1 = mesh.positions[t[1]];
    const Eigen::Vector3d& p2 = mesh.positions[t[2]];
    const double faceArea = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    const Eigen::Vector3d p[3] = {p0, p1, p2};
    int obtuse = -1;
    for (int k = 0; k < 3; ++k)
      if ((p[(k + 1) % 3] - p[k]).dot(p[(k + 2) % 3] - p[k]) < 0.0) obtuse = k;
    if (obtuse >= 0) {
      // Voronoi region leaves an obtuse triangle: split its area 1/2, 1/4, 1/4.
      for (int k = 0; k < 3; ++k) area[t[k]] += faceArea * (k == obtuse ? 0.5 : 0.25);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      // Voronoi area at corner k: (|e_ka|^2 cot(angle at b) + |e_kb|^2 cot(angle at a)) / 8.
      const double cotB = cotangent(p[k] - p[b], p[a] - p[b]);
      const double cotA = cotangent(p[k] - p[a], p[b] - p[a]);
      area[t[k]] += ((p[a] - p[k]).squaredNorm() * cotB + (p[b] - p[k]).squaredNorm() * cotA) / 8.0;
    }
  }
  return area;
}

CornerTable cornerTable(const TriMesh& mesh) {
  CornerTable table;
  table.angle.resize(mesh.triangles.size());
  table.halfCotangent.resize(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto& t = mesh.triangles[f];
      // The same operations, in the same order, as FlatteningProblem's own.
      const Eigen::Vector3d u = mesh.positions[t[k]] - mesh.positions[t[(k + 2) % 3]];
      const Eigen::Vector3d v = mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[(k + 2) % 3]];
      const double sine = u.cross(v).norm(), cosine = u.dot(v);
      table.angle[f][k] = std::atan2(sine, cosine);
      table.halfCotangent[f][k] = 0.5 * cornerCotangent(sine, cosine);
    }
  return table;
}

Eigen::VectorXd angleDeficits(const TriMesh& mesh) {
  Eigen::VectorXd deficit = Eigen::VectorXd::Constant(mesh.numVertices(), 2.0 * M_PI);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = mesh.positions[t[k]];
      deficit[t[k]] -= angle(mesh.positions[t[(k + 1) % 3]] - p, mesh.positions[t[(k + 2) % 3]] - p);
    }
  return deficit;
}

std::vector<Eigen::Vector3d> vertexNormals(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> normal(mesh.numVertices(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    // The cross product's length is twice the area: an area weighting for free.
    const Eigen::Vector3d n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int v : t) normal[v] += n;
  }
  for (auto& n : normal) {
    const double len = n.norm();
    if (len > 0) n /= len;
  }
  return normal;
}

}  // namespace plush
