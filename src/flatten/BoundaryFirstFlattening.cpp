#include "flatten/BoundaryFirstFlattening.h"

#include "fields/Laplacian.h"
#include "flatten/ArapRefine.h"
#include "mesh/Errors.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/OrderingMethods>

#include <algorithm>
#include <cmath>

namespace plush {
namespace {
// From this many interior vertices on, a piece orders itself: the whole
// mesh's order left 1.4 to 1.9 times the fill in the teddy's big pieces,
// and factorising them costs more than ordering them.
constexpr int kOwnOrderingFrom = 2000;
}  // namespace

SourceMesh sourceMesh(const TriMesh& mesh) {
  SourceMesh source;
  source.corners = cornerTable(mesh);
  SparseMatrix stiffness = cotanStiffness(mesh);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;  // Eigen's orderings give P^-1
  Eigen::AMDOrdering<int>()(stiffness, order);
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> rank = order.inverse();
  source.eliminationRank.assign(rank.indices().data(), rank.indices().data() + rank.size());
  return source;
}

FlatteningProblem::FlatteningProblem(const TriMesh& disk, const std::vector<int>& loop, CutFrom cut)
    : disk_(disk), loop_(loop) {
  const int n = disk.numVertices();
  const int nb = static_cast<int>(loop.size());
  if (nb < 3) throw InvalidInput("flattening: the boundary loop has fewer than 3 vertices");
  std::vector<int> boundaryIndex(n, -1);
  interiorIndex_.assign(n, -1);
  for (int k = 0; k < nb; ++k) boundaryIndex[loop[k]] = k;
  for (int v = 0; v < n; ++v)
    if (boundaryIndex[v] < 0) interiorIndex_[v] = interiorCount_++;
  usesSourceOrder_ = cut.source && cut.vertices && interiorCount_ < kOwnOrderingFrom;
  if (usesSourceOrder_) {
    std::vector<std::pair<int, int>> byRank;  // (rank in the mesh, disk vertex)
    byRank.reserve(interiorCount_);
    for (int v = 0; v < n; ++v)
      if (boundaryIndex[v] < 0) byRank.push_back({cut.source->eliminationRank[(*cut.vertices)[v]], v});
    std::sort(byRank.begin(), byRank.end());
    for (int k = 0; k < interiorCount_; ++k) interiorIndex_[byRank[k].second] = k;
  }
  const int ni = interiorCount_;

  // Blocks A_II and A_BI of the cotangent stiffness and the angle defects,
  // in one pass: a corner's cross and dot give both its cotangent and its
  // angle. (This runs for every piece the removal tries; the sums run in the
  // order of cotanStiffness and angleDeficits, so the numbers are theirs.)
  // Of A_II only the triangle its solver reads is assembled.
  std::vector<Eigen::Triplet<double>> ii, bi;
  ii.reserve(8 * disk.triangles.size());
  auto add = [&](int r, int c, double value) {
    const int ci = interiorIndex_[c];
    if (ci < 0) return;
    const int ri = interiorIndex_[r];
    if (ri < 0) bi.emplace_back(boundaryIndex[r], ci, value);
    else if (usesSourceOrder_ ? ri <= ci : ri >= ci) ii.emplace_back(ri, ci, value);
  };
  Eigen::VectorXd deficit = Eigen::VectorXd::Constant(n, 2.0 * M_PI);  // 2 pi - sum of angles
  const CornerTable* corners = cut.source && cut.faces ? &cut.source->corners : nullptr;
  halfCot_.resize(disk.triangles.size());
  for (std::size_t f = 0; f < disk.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      // The corner opposite edge ij is o.
      const auto& t = disk.triangles[f];
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      double w;
      if (corners) {
        const int g = (*cut.faces)[f];
        deficit[o] -= corners->angle[g][k];
        w = corners->halfCotangent[g][k];
      } else {
        const Eigen::Vector3d u = disk.positions[i] - disk.positions[o];
        const Eigen::Vector3d v = disk.positions[j] - disk.positions[o];
        const double sine = u.cross(v).norm(), cosine = u.dot(v);
        deficit[o] -= std::atan2(sine, cosine);
        w = 0.5 * cornerCotangent(sine, cosine);
      }
      halfCot_[f][k] = w;
      add(i, j, -w);
      add(j, i, -w);
      add(i, i, w);
      add(j, j, w);
    }
  SparseMatrix aII(ni, ni);
  aII.setFromTriplets(ii.begin(), ii.end());
  aBI_.resize(nb, ni);
  aBI_.setFromTriplets(bi.begin(), bi.end());

  Eigen::VectorXd h = Eigen::VectorXd::Zero(nb);
  if (ni > 0) {
    const bool factorised = usesSourceOrder_ ? (presorted_.compute(aII), presorted_.info() == Eigen::Success)
                                             : (solver_.compute(aII), solver_.info() == Eigen::Success);
    if (!factorised) throw SolverFailure("flattening: the Laplacian could not be factorised");
    Eigen::VectorXd omega(ni);
    for (int v = 0; v < n; ++v)
      if (interiorIndex_[v] >= 0) omega[interiorIndex_[v]] = deficit[v];
    const Eigen::VectorXd uI = solveInterior(-omega).col(0);
    // Normal derivative of u at the boundary (u_B = 0).
    h = aBI_ * uI;
  }
  length_.resize(nb);
  for (int k = 0; k < nb; ++k) length_[k] = (disk.positions[loop[(k + 1) % nb]] - disk.positions[loop[k]]).norm();
  // Edge k turns at loop[k] from edge k-1 by the geodesic curvature
  // pi - (sum of angles) plus the normal derivative.
  tangent_.resize(2, nb);
  double angle = 0.0;
  for (int k = 0; k < nb; ++k) {
    if (k > 0) angle += (deficit[loop[k]] - M_PI) + h[k];
    tangent_(0, k) = std::cos(angle);
    tangent_(1, k) = std::sin(angle);
  }
}

Flattening FlatteningProblem::extend(const Eigen::VectorXd& lengths) const {
  const int n = disk_.numVertices();
  const int nb = static_cast<int>(loop_.size());
  Flattening out;
  out.uv.assign(n, Eigen::Vector2d::Zero());
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < nb; ++k) {
    if (!(lengths[k] > 0)) throw SolverFailure("flattening: closing the boundary needs a non-positive edge length");
    out.maxBoundaryLengthChange = std::max(out.maxBoundaryLengthChange, std::abs(lengths[k] - length_[k]) / length_[k]);
    out.uv[loop_[k]] = p;
    p += lengths[k] * tangent_.col(k);
  }
  if (interiorCount_ > 0) {
    const Eigen::MatrixXd xI = solveInterior(boundaryPull(out.uv));
    if (!xI.allFinite())
      throw SolverFailure("flattening: the harmonic extension failed");
    for (int v = 0; v < n; ++v)
      if (interiorIndex_[v] >= 0) out.uv[v] = xI.row(interiorIndex_[v]).transpose();
  }
  return out;
}

void FlatteningProblem::relaxInterior(std::vector<Eigen::Vector2d>& uv, int iterations, const ArapDone& done) const {
  if (interiorCount_ == 0) return;
  InteriorSystem system;
  system.interiorIndex = &interiorIndex_;
  system.interiorCount = interiorCount_;
  system.solve = [this](const Eigen::MatrixXd& rhs) { return solveInterior(rhs); };
  system.boundaryTerm = [this](const std::vector<Eigen::Vector2d>& at) { return boundaryPull(at); };
  arapRefine(disk_, halfCot_, system, uv, iterations, done);
}

Eigen::MatrixXd FlatteningProblem::boundaryPull(const std::vector<Eigen::Vector2d>& uv) const {
  const int nb = static_cast<int>(loop_.size());
  Eigen::MatrixXd xB(nb, 2);
  for (int k = 0; k < nb; ++k) xB.row(k) = uv[loop_[k]].transpose();
  return -(SparseMatrix(aBI_.transpose()) * xB);
}

Eigen::MatrixXd FlatteningProblem::solveInterior(const Eigen::MatrixXd& rhs) const {
  return usesSourceOrder_ ? Eigen::MatrixXd(presorted_.solve(rhs)) : Eigen::MatrixXd(solver_.solve(rhs));
}

Eigen::VectorXd closeCurve(const Eigen::VectorXd& lengths, const Eigen::MatrixXd& tangents) {
  // N = diag(lengths) stays a diagonal: as a dense matrix it made every
  // piece check O(boundary^2).
  const auto n = lengths.asDiagonal();
  const Eigen::Matrix2d gram = tangents * n * tangents.transpose();
  const Eigen::Vector2d gap = tangents * lengths;
  return lengths - n * (tangents.transpose() * gram.ldlt().solve(gap));
}

Flattening flattenLengthPreserving(const TriMesh& disk, const std::vector<int>& loop, CutFrom cut) {
  const FlatteningProblem problem(disk, loop, cut);
  return problem.extend(closeCurve(problem.boundaryLengths(), problem.boundaryTangents()));
}

}  // namespace plush
