#include "flatten/ArapRefine.h"

#include <Eigen/Geometry>

#include <cmath>

namespace plush {

void arapRefine(const TriMesh& disk, const HalfCotangents& halfCot, const InteriorSystem& system,
                std::vector<Eigen::Vector2d>& uv, int iterations, const ArapDone& done) {
  if (system.interiorCount == 0 || iterations <= 0) return;
  const std::vector<int>& interior = *system.interiorIndex;
  const int nt = disk.numTriangles();
  // Each triangle laid isometrically in its own plane: corner 0 at the
  // origin, corner 1 on +x.
  std::vector<std::array<Eigen::Vector2d, 3>> rest(nt);
  for (int f = 0; f < nt; ++f) {
    const auto& t = disk.triangles[f];
    const Eigen::Vector3d e1 = disk.positions[t[1]] - disk.positions[t[0]];
    const Eigen::Vector3d e2 = disk.positions[t[2]] - disk.positions[t[0]];
    const double l1 = e1.norm();
    const double x2 = l1 > 0 ? e1.dot(e2) / l1 : 0.0;
    const double y2 = l1 > 0 ? e1.cross(e2).norm() / l1 : 0.0;
    rest[f] = {Eigen::Vector2d::Zero(), Eigen::Vector2d(l1, 0.0), Eigen::Vector2d(x2, y2)};
  }
  const Eigen::MatrixXd boundary = system.boundaryTerm(uv);  // fixed: the boundary does not move
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd rhs = boundary;
    double* rx = rhs.col(0).data();
    double* ry = rhs.col(1).data();
    for (int f = 0; f < nt; ++f) {
      const auto& t = disk.triangles[f];
      // Local step: the rotation R maximising sum_k c_k (u_i - u_j) . R (x_i - x_j).
      double a = 0, b = 0;  // cos and sin parts of tr(R S^T)
      for (int k = 0; k < 3; ++k) {
        const int i = k, j = (k + 1) % 3;
        const Eigen::Vector2d eu = uv[t[i]] - uv[t[j]], ex = rest[f][i] - rest[f][j];
        const double c = halfCot[f][k];
        a += c * (eu.x() * ex.x() + eu.y() * ex.y());
        b += c * (eu.y() * ex.x() - eu.x() * ex.y());
      }
      const double norm = std::sqrt(a * a + b * b);
      const double cosine = norm > 0 ? a / norm : 1.0, sine = norm > 0 ? b / norm : 0.0;
      // Global step's right-hand side: sum_j c_ij R (x_i - x_j) at each interior i.
      for (int k = 0; k < 3; ++k) {
        const int i = k, j = (k + 1) % 3;
        const Eigen::Vector2d ex = rest[f][i] - rest[f][j];
        const Eigen::Vector2d rotated(cosine * ex.x() - sine * ex.y(), sine * ex.x() + cosine * ex.y());
        const double c = halfCot[f][k];
        if (const int r = interior[t[i]]; r >= 0) rx[r] += c * rotated.x(), ry[r] += c * rotated.y();
        if (const int r = interior[t[j]]; r >= 0) rx[r] -= c * rotated.x(), ry[r] -= c * rotated.y();
      }
    }
    const Eigen::MatrixXd x = system.solve(rhs);
    if (!x.allFinite()) return;  // keep the last good placement
    for (int v = 0; v < disk.numVertices(); ++v)
      if (interior[v] >= 0) uv[v] = x.row(interior[v]).transpose();
    if (done && done(uv)) return;
  }
}

}  // namespace plush
