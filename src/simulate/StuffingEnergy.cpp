#include "simulate/StuffingEnergy.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace plush {
namespace {

Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The volume's reference point: any point gives the same volume of a closed
// surface, and one near the surface keeps the products small.
Eigen::Vector3d referencePoint(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size() / 3);
  return n > 0 ? Eigen::Vector3d(Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, n).rowwise().mean()) : Eigen::Vector3d::Zero();
}

}  // namespace

StuffingEnergy::StuffingEnergy(const SewnSurface& surface, const MembraneModuli& moduli, double rigidity,
                               double pressure)
    : vertices_(surface.numVertices()), triangles_(surface.triangles), moduli_(moduli),
      hinges_(bendingHinges(surface, rigidity)), pressure_(pressure) {
  elements_.reserve(surface.rest.size());
  for (const auto& rest : surface.rest) elements_.push_back(membraneElement(rest));
  // The pattern: every vertex pair on a triangle or a hinge, lower triangle.
  std::vector<std::vector<int>> below(vertices_);  // below[j]: vertices i >= j coupled to j
  const auto couple = [&](int i, int j) { below[std::min(i, j)].push_back(std::max(i, j)); };
  for (const auto& t : triangles_)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) couple(t[a], t[b]);
  for (const BendingHinge& h : hinges_)
    for (int a = 0; a < 4; ++a)
      for (int b = a; b < 4; ++b) couple(h.vertex[a], h.vertex[b]);
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < vertices_; ++j) {
    auto& list = below[j];
    list.push_back(j);
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int i : list)
      for (int beta = 0; beta < 3; ++beta)
        for (int alpha = (i == j ? beta : 0); alpha < 3; ++alpha) entries.emplace_back(3 * i + alpha, 3 * j + beta, 0.0);
  }
  pattern_.resize(dofs(), dofs());
  pattern_.setFromTriplets(entries.begin(), entries.end());
  pattern_.makeCompressed();
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  const auto position = [&](int row, int col) {
    return static_cast<int>(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner);
  };
  diagonal_.resize(dofs());
  for (int k = 0; k < dofs(); ++k) diagonal_[k] = position(k, k);
  triangleEntries_.assign(81 * triangles_.size(), -1);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int alpha = 0; alpha < 3; ++alpha)
          for (int beta = 0; beta < 3; ++beta) {
            const int row = 3 * triangles_[t][a] + alpha, col = 3 * triangles_[t][b] + beta;
            if (row >= col) triangleEntries_[81 * t + 9 * (3 * a + alpha) + 3 * b + beta] = position(row, col);
          }
  bendingValues_ = Eigen::VectorXd::Zero(pattern_.nonZeros());
  for (const BendingHinge& h : hinges_)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int alpha = 0; alpha < 3; ++alpha) {
          const int row = 3 * h.vertex[a] + alpha, col = 3 * h.vertex[b] + alpha;
          if (row >= col) bendingValues_[position(row, col)] += h.weight * h.coefficient[a] * h.coefficient[b];
        }
}

std::array<Eigen::Vector3d, 3> StuffingEnergy::corners(const Eigen::VectorXd& x, int t) const {
  const auto& tri = triangles_[t];
  return {x.segment<3>(3 * tri[0]), x.segment<3>(3 * tri[1]), x.segment<3>(3 * tri[2])};
}

double StuffingEnergy::volume(const Eigen::VectorXd& x) const {
  const Eigen::Vector3d o = referencePoint(x);
  double v = 0;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto c = corners(x, t);
    v += (c[0] - o).dot((c[1] - o).cross(c[2] - o));
  }
  return v / 6;
}

double StuffingEnergy::energy(const Eigen::VectorXd& x) const {
  double e = 0;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) e += membraneEnergy(elements_[t], moduli_, corners(x, t));
  for (const BendingHinge& h : hinges_) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) v += h.coefficient[a] * x.segment<3>(3 * h.vertex[a]);
    e += 0.5 * h.weight * v.squaredNorm();
  }
  return e - pressure_ * volume(x);
}

double StuffingEnergy::energy(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const {
  gradient = Eigen::VectorXd::Zero(dofs());
  double e = 0;
  Eigen::Matrix<double, 9, 1> g;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    e += membraneEnergy(elements_[t], moduli_, corners(x, t), &g);
    for (int a = 0; a < 3; ++a) gradient.segment<3>(3 * triangles_[t][a]) += g.segment<3>(3 * a);
  }
  for (const BendingHinge& h : hinges_) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) v += h.coefficient[a] * x.segment<3>(3 * h.vertex[a]);
    e += 0.5 * h.weight * v.squaredNorm();
    for (int a = 0; a < 4; ++a) gradient.segment<3>(3 * h.vertex[a]) += h.weight * h.coefficient[a] * v;
  }
  gradient -= pressureForce(x);
  return e - pressure_ * volume(x);
}

Eigen::VectorXd StuffingEnergy::pressureForce(const Eigen::VectorXd& x) const {
  const Eigen::Vector3d o = referencePoint(x);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs());
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto c = corners(x, t);
    const Eigen::Vector3d p0 = c[0] - o, p1 = c[1] - o, p2 = c[2] - o;
    f.segment<3>(3 * triangles_[t][0]) += p1.cross(p2);
    f.segment<3>(3 * triangles_[t][1]) += p2.cross(p0);
    f.segment<3>(3 * triangles_[t][2]) += p0.cross(p1);
  }
  return f * (pressure_ / 6);
}

void StuffingEnergy::hessian(const Eigen::VectorXd& x, Eigen::SparseMatrix<double>& H) const {
  if (H.nonZeros() != pattern_.nonZeros() || H.rows() != pattern_.rows()) H = pattern_;
  Eigen::Map<Eigen::VectorXd>(H.valuePtr(), H.nonZeros()) = bendingValues_;
  double* values = H.valuePtr();
  const Eigen::Vector3d o = referencePoint(x);
  Eigen::Matrix<double, 9, 9> local;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto c = corners(x, t);
    membraneEnergy(elements_[t], moduli_, c, nullptr, &local);
    // -p d2V/dx_a dx_b = p/6 [x_c]x for (a, b, c) in cyclic order.
    const double k = pressure_ / 6;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, cc = (a + 2) % 3;
      const Eigen::Matrix3d block = k * crossMatrix(c[cc] - o);
      local.block<3, 3>(3 * a, 3 * b) += block;
      local.block<3, 3>(3 * b, 3 * a) -= block;
    }
    const int* where = &triangleEntries_[81 * t];
    for (int e = 0; e < 81; ++e)
      if (where[e] >= 0) values[where[e]] += local(e / 9, e % 9);
  }
}

std::array<int, 3> StuffingEnergy::clothStates(const Eigen::VectorXd& x) const {
  std::array<int, 3> count{0, 0, 0};
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    ClothState state = ClothState::Slack;
    membraneEnergy(elements_[t], moduli_, corners(x, t), nullptr, nullptr, &state);
    ++count[static_cast<int>(state)];
  }
  return count;
}

}  // namespace plush
