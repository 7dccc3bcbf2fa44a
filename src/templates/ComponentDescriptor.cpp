#include "templates/ComponentDescriptor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {
namespace {

constexpr double kShapeWeight = 0.7;  // of the score (the header says why)

// The farthest hit of the ray from `origin` along `direction` with the mesh
// (Moller-Trumbore); 0 when it hits nothing.
double farthestHit(const TriMesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  double farthest = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.positions[t[0]];
    const Eigen::Vector3d e1 = mesh.positions[t[1]] - a, e2 = mesh.positions[t[2]] - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    farthest = std::max(farthest, e2.dot(q) / det);
  }
  return farthest;
}

double meanNearest(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  double sum = 0.0;
  for (const auto& c : from) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& d : to) nearest = std::min(nearest, (c - d).norm());
    sum += nearest;
  }
  return sum / static_cast<double>(from.size());
}

}  // namespace

const std::array<Eigen::Vector3d, 20>& descriptorDirections() {
  static const std::array<Eigen::Vector3d, 20> directions = [] {
    const double phi = (1 + std::sqrt(5.0)) / 2, inv = 1 / phi;
    std::array<Eigen::Vector3d, 20> d;
    int k = 0;
    for (int sx : {1, -1})
      for (int sy : {1, -1})
        for (int sz : {1, -1}) d[k++] = Eigen::Vector3d(sx, sy, sz);
    for (int s1 : {1, -1})
      for (int s2 : {1, -1}) {
        d[k++] = Eigen::Vector3d(0, s1 * inv, s2 * phi);
        d[k++] = Eigen::Vector3d(s1 * inv, s2 * phi, 0);
        d[k++] = Eigen::Vector3d(s1 * phi, 0, s2 * inv);
      }
    for (auto& v : d) v.normalize();
    return d;
  }();
  return directions;
}

ComponentFrame principalFrame(const TriMesh& mesh) {
  ComponentFrame frame;
  const Eigen::Vector3d centroid = areaCentroid(mesh);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double a = triangleArea(mesh, f) / 3.0;
    for (int v : mesh.triangles[f]) {
      const Eigen::Vector3d d = mesh.positions[v] - centroid;
      covariance += a * d * d.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts ascending; the largest spread comes first here.
  Eigen::Matrix3d axes;
  for (int k = 0; k < 3; ++k) axes.col(k) = solver.eigenvectors().col(2 - k);
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  frame.center = centroid;
  frame.axes = axes;
  frame.radius = 0.0;
  for (const auto& p : mesh.positions) frame.radius = std::max(frame.radius, (p - centroid).norm());
  if (frame.radius <= 0) frame.radius = 1.0;
  return frame;
}

ComponentDescriptor describeComponent(const TriMesh& mesh, const std::vector<std::vector<Eigen::Vector3d>>& lines) {
  ComponentDescriptor d;
  d.frame = principalFrame(mesh);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d& u = descriptorDirections()[i];
    d.shape[i] = farthestHit(mesh, d.frame.center, d.frame.axes * u);
    d.shapeSwapped[i] = farthestHit(mesh, d.frame.center, d.frame.axes * Eigen::Vector3d(u.y(), u.x(), u.z()));
  }
  for (auto* f : {&d.shape, &d.shapeSwapped}) {
    double norm = 0.0;
    for (double v : *f) norm += v * v;
    if (norm > 0)
      for (double& v : *f) v /= std::sqrt(norm);
  }
  for (const auto& line : lines) {
    if (line.empty()) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : line) c += p;
    d.structureCentres.push_back(d.frame.normalised(c / static_cast<double>(line.size())));
  }
  return d;
}

TemplateMatch compareComponents(const ComponentDescriptor& a, const ComponentDescriptor& b, const Eigen::Matrix3d& flip) {
  TemplateMatch m;
  m.flip = flip;
  // Template direction d_i is query direction flip^T d_i: one of the 20
  // directions or of their swapped twins.
  double difference = 0.0;
  const auto& directions = descriptorDirections();
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d d = flip.transpose() * directions[i];
    const Eigen::Vector3d swapped(d.y(), d.x(), d.z());
    // An even permutation keeps the 20 (take f), an odd one swaps them
    // (shapeSwapped[j] is measured along swap(d_j)); the 8 cube corners are
    // in both sets, and an even permutation must read them from f.
    const bool even = flip.cwiseAbs().determinant() > 0;
    double value = 0.0;
    for (int j = 0; j < 20; ++j) {
      if (even && (directions[j] - d).squaredNorm() < 1e-12) value = a.shape[j];
      if (!even && (directions[j] - swapped).squaredNorm() < 1e-12) value = a.shapeSwapped[j];
    }
    difference += std::abs(value - b.shape[i]);
  }
  m.shape = 100.0 * (1.0 - difference / (2.0 * std::sqrt(10.0)));
  std::vector<Eigen::Vector3d> ca;
  for (const auto& c : a.structureCentres) ca.push_back(flip * c);
  const auto& cb = b.structureCentres;
  if (ca.empty() && cb.empty()) m.structure = 100.0;
  else if (ca.empty() || cb.empty()) m.structure = 0.0;
  else m.structure = 100.0 * (1.0 - 0.25 * (meanNearest(ca, cb) + meanNearest(cb, ca)));
  m.score = kShapeWeight * m.shape + (1.0 - kShapeWeight) * m.structure;
  return m;
}

TemplateMatch bestMatch(const ComponentDescriptor& query, const ComponentDescriptor& candidate) {
  TemplateMatch best;
  best.score = -std::numeric_limits<double>::infinity();
  std::array<int, 3> order{0, 1, 2};
  do {
    for (int s = 0; s < 8; ++s) {
      Eigen::Matrix3d flip = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) flip(k, order[k]) = (s >> k) & 1 ? -1.0 : 1.0;
      const TemplateMatch m = compareComponents(query, candidate, flip);
      if (m.score > best.score + 1e-12) best = m;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

std::vector<TemplateMatch> retrieveTemplates(const ComponentDescriptor& query,
                                             const std::vector<ComponentDescriptor>& library, int count) {
  std::vector<TemplateMatch> matches;
  for (std::size_t k = 0; k < library.size(); ++k) {
    TemplateMatch m = bestMatch(query, library[k]);
    m.index = static_cast<int>(k);
    matches.push_back(m);
  }
  std::stable_sort(matches.begin(), matches.end(),
                   [](const TemplateMatch& a, const TemplateMatch& b) { return a.score > b.score; });
  if (static_cast<int>(matches.size()) > count) matches.resize(count);
  return matches;
}

}  // namespace plush
