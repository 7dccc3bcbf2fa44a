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
  const bool cutFromSource = cut.source && cut.vertices;
  // The inside piece's interior first, in its order; the rest after it in the mesh's order.
  int insideCount = 0;
  if (cutFromSource && interiorCount_ >= kOwnOrderingFrom && cut.inside) {
    for (int v = 0; v < n; ++v)
      if (boundaryIndex[v] < 0) insideCount += cut.inside->row[(*cut.vertices)[v]] >= 0;
    // Past a third of the interior outside the inside piece, the rest (in
    // the mesh's order) and its rim cost more than ordering the disk afresh
    // (a strip joined along a whole ring, the inside piece about half).
    if (insideCount != cut.inside->ldlt.size() || 3 * insideCount < 2 * interiorCount_) insideCount = 0;
  }
  if (cutFromSource && interiorCount_ < kOwnOrderingFrom) elimination_ = Elimination::SourceOrder;
  else if (insideCount > 0) elimination_ = Elimination::AfterInside;
  else if (cutFromSource && cut.keepsFactor) elimination_ = Elimination::OwnOrderKept;
  if (elimination_ == Elimination::AfterInside || elimination_ == Elimination::OwnOrderKept)
    factor_ = std::make_shared<InteriorFactor>();
  if (elimination_ == Elimination::SourceOrder || elimination_ == Elimination::AfterInside) {
    // The vertices around the inside piece's interior (the seams removed
    // around it) go last: they separate it from the rest, which then fills
    // nothing into its rows.
    std::vector<char> rim(insideCount > 0 ? n : 0, 0);
    if (insideCount > 0)
      for (const auto& t : disk.triangles)
        for (int k = 0; k < 3; ++k)
          if (cut.inside->row[(*cut.vertices)[t[k]]] >= 0) rim[t[(k + 1) % 3]] = rim[t[(k + 2) % 3]] = 1;
    const long long meshVertices = static_cast<long long>(cut.source->eliminationRank.size());
    std::vector<std::pair<long long, int>> byRank;  // (rank in the mesh, the rim after the rest; disk vertex)
    byRank.reserve(interiorCount_ - insideCount);
    for (int v = 0; v < n; ++v) {
      if (boundaryIndex[v] >= 0) continue;
      const int g = (*cut.vertices)[v];
      const int inside = insideCount > 0 ? cut.inside->row[g] : -1;
      if (inside >= 0) interiorIndex_[v] = inside;
      else byRank.push_back({cut.source->eliminationRank[g] + (insideCount > 0 && rim[v] ? meshVertices : 0), v});
    }
    std::sort(byRank.begin(), byRank.end());
    for (std::size_t k = 0; k < byRank.size(); ++k)
      interiorIndex_[byRank[k].second] = insideCount + static_cast<int>(k);
  }
  const int ni = interiorCount_;
  // The presorted solvers read the upper triangle; the extended one only its
  // columns after the inside piece's.
  const bool upper = elimination_ == Elimination::SourceOrder || elimination_ == Elimination::AfterInside;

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
    else if (upper ? ri <= ci && ci >= insideCount : ri >= ci) ii.emplace_back(ri, ci, value);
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
  if (elimination_ == Elimination::OwnOrderKept && ni > 0) renumberByOwnOrder(aII, ii, bi);
  keepsFactor_ = factor_ && cut.keepsFactor;
  if (keepsFactor_) {
    factor_->row.assign(cut.source->eliminationRank.size(), -1);
    for (int v = 0; v < n; ++v)
      if (interiorIndex_[v] >= 0) factor_->row[(*cut.vertices)[v]] = interiorIndex_[v];
  }
  aBI_.resize(nb, ni);
  aBI_.setFromTriplets(bi.begin(), bi.end());

  Eigen::VectorXd h = Eigen::VectorXd::Zero(nb);
  if (ni > 0) {
    bool factorised = false;
    switch (elimination_) {
      case Elimination::OwnOrder: factorised = (solver_.compute(aII), solver_.info() == Eigen::Success); break;
      case Elimination::SourceOrder: factorised = (presorted_.compute(aII), presorted_.info() == Eigen::Success); break;
      case Elimination::AfterInside: factorised = factor_->ldlt.factorize(aII, &cut.inside->ldlt); break;
      case Elimination::OwnOrderKept: factorised = factor_->ldlt.factorize(aII); break;
    }
    if (!factorised) throw SolverFailure("flattening: the Laplacian could not be factorised");
    if (factor_)
      factor_->ownOrderFill = elimination_ == Elimination::AfterInside
                                  ? cut.inside->ownOrderFill
                                  : static_cast<double>(factor_->ldlt.nonZeros()) / factor_->ldlt.size();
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

Flattening FlatteningProblem::extend(const Eigen::VectorXd& lengths, const Eigen::MatrixXd& tangents) const {
  const int n = disk_.numVertices();
  const int nb = static_cast<int>(loop_.size());
  Flattening out;
  out.uv.assign(n, Eigen::Vector2d::Zero());
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < nb; ++k) {
    if (!(lengths[k] > 0)) throw SolverFailure("flattening: closing the boundary needs a non-positive edge length");
    out.maxBoundaryLengthChange = std::max(out.maxBoundaryLengthChange, std::abs(lengths[k] - length_[k]) / length_[k]);
    out.uv[loop_[k]] = p;
    p += lengths[k] * tangents.col(k);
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
  switch (elimination_) {
    case Elimination::SourceOrder: return presorted_.solve(rhs);
    case Elimination::AfterInside:
    case Elimination::OwnOrderKept: return factor_->ldlt.solve(rhs);
    case Elimination::OwnOrder: break;
  }
  return solver_.solve(rhs);
}

void FlatteningProblem::renumberByOwnOrder(SparseMatrix& aII, std::vector<Eigen::Triplet<double>>& ii,
                                           std::vector<Eigen::Triplet<double>>& bi) {
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;  // Eigen's orderings give P^-1
  Eigen::AMDOrdering<int>()(SparseMatrix(aII.selfadjointView<Eigen::Lower>()), order);
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> rank = order.inverse();
  const int* to = rank.indices().data();
  // A_II was assembled as its lower triangle: each pair once, so the
  // renumbered pair is its upper one.
  for (auto& t : ii) {
    const int a = to[t.row()], b = to[t.col()];
    t = Eigen::Triplet<double>(std::min(a, b), std::max(a, b), t.value());
  }
  for (auto& t : bi) t = Eigen::Triplet<double>(t.row(), to[t.col()], t.value());
  aII.setZero();
  aII.setFromTriplets(ii.begin(), ii.end());
  for (int& index : interiorIndex_)
    if (index >= 0) index = to[index];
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
