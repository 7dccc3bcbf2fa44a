// Length-preserving flattening of a disk (Boundary First Flattening,
// Sawhney and Crane 2017, with zero scale factor on the boundary; the
// free-boundary variant of Wang 2008's length-preserved flattening).
//
// With u = 0 on the boundary the conformal flattening keeps every boundary
// edge's 3D length, so the two sides of a seam come out equally long. The
// interior scale factors solve  A_II u_I = -Omega_I  (A cotangent stiffness,
// Omega the angle defects); the flat boundary turns by k~ = k + A_BI u_I at
// each boundary vertex; the resulting curve is closed with the smallest
// length-weighted change of its edge lengths; the interior is the harmonic
// extension of the boundary (the coordinates of a conformal map are harmonic).
//
// Closing one piece on its own changes its boundary lengths a little, so
// the two sides of a seam could drift apart; the pattern closes all pieces
// together instead, with one length per seam edge
// (pattern/JointClosing.h), and then calls FlatteningProblem::extend.
#pragma once

#include "fields/Laplacian.h"
#include "flatten/ArapRefine.h"
#include "flatten/PrefixLdlt.h"
#include "mesh/TriMesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include <memory>
#include <vector>

namespace plush {

struct Flattening {
  std::vector<Eigen::Vector2d> uv;    // per vertex, same units as the 3D mesh
  /// Largest relative change |l2D - l3D| / l3D of a boundary edge made by closing the curve.
  double maxBoundaryLengthChange = 0.0;
};

/// What every piece cut from one mesh can share, made once for the seam
/// removal, which flattens thousands of them: the corners' angles and
/// cotangents, and an elimination order of the whole mesh's vertices (AMD on
/// its Laplacian) that a small piece's interior follows instead of ordering
/// itself, since ordering a small piece costs more than factorising it.
struct SourceMesh {
  CornerTable corners;
  std::vector<int> eliminationRank;  // per mesh vertex
};
SourceMesh sourceMesh(const TriMesh& mesh);

/// From this many interior vertices on, a piece cut from a SourceMesh orders
/// itself (AMD) instead of following the mesh's order: in a big piece the
/// whole mesh's order leaves much more fill, and factorising that costs
/// more than ordering the piece.
constexpr int kOwnOrderingFrom = 2000;

/// A big piece's interior stiffness A_II factorised, in the order it was
/// eliminated in, for the bigger pieces that contain it: their factorisation
/// starts from it (PrefixLdlt).
struct InteriorFactor {
  PrefixLdlt ldlt;
  std::vector<int> row;  // per mesh vertex: its row in ldlt, -1 off the piece's interior
  /// Entries of L per row in the factor this one started from at first, the
  /// one that ordered itself: a factor started from factors again and again
  /// fills in, and is best made afresh when it has filled in much more.
  double ownOrderFill = 0.0;
};

/// A disk cut from a SourceMesh: the mesh face of each disk triangle (same
/// corner order) and the mesh vertex of each disk vertex (Patch::globalFace,
/// Patch::globalVertex). Empty: the disk stands alone.
struct CutFrom {
  const SourceMesh* source = nullptr;
  const std::vector<int>* faces = nullptr;
  const std::vector<int>* vertices = nullptr;
  /// A piece inside this disk whose interior is all interior here: a disk
  /// that orders itself puts that interior first, in its order, and starts
  /// from its factor. The same flattening to rounding.
  const InteriorFactor* inside = nullptr;
  /// A disk that orders itself (or starts from `inside`) keeps its factor
  /// for interiorFactor(), so that a bigger disk can start from it.
  bool keepsFactor = false;
};

/// One disk, factorised once: its boundary's flat turning, then any closed
/// boundary lengths extended to the interior.
class FlatteningProblem {
 public:
  /// Input: a disk mesh (Patch::isDisk) and its boundary loop, counter-clockwise.
  /// Throws InvalidInput for a loop of fewer than 3 vertices, SolverFailure
  /// when the factorisation fails. With `cut`, the corners are looked up in
  /// its SourceMesh, and a small piece's interior is eliminated in its order
  /// (the same flattening, to rounding).
  FlatteningProblem(const TriMesh& disk, const std::vector<int>& boundaryLoop, CutFrom cut = {});

  /// 3D length of boundary edge k (loop[k] to loop[k+1]).
  const Eigen::VectorXd& boundaryLengths() const { return length_; }
  /// Unit direction of boundary edge k in the plane (edge 0 along +x).
  const Eigen::MatrixXd& boundaryTangents() const { return tangent_; }

  /// Lays the boundary edges with the given lengths along the tangents
  /// (they should close: sum l_k T_k = 0; any gap is left at the last edge)
  /// and extends harmonically inside. Throws SolverFailure on a non-positive length.
  Flattening extend(const Eigen::VectorXd& lengths) const { return extend(lengths, tangent_); }
  /// The same along other directions (2 x boundary edges; the joint closing
  /// turns them a little).
  Flattening extend(const Eigen::VectorXd& lengths, const Eigen::MatrixXd& tangents) const;

  /// Moves the interior of `uv` (a flattening of this disk) by `iterations`
  /// ARAP steps with the boundary held (flatten/ArapRefine), through this
  /// problem's factorisation; `done` may stop it sooner.
  void relaxInterior(std::vector<Eigen::Vector2d>& uv, int iterations, const ArapDone& done = {}) const;

  /// With CutFrom::keepsFactor, the factorised interior (null when the disk
  /// followed the mesh's order).
  std::shared_ptr<const InteriorFactor> interiorFactor() const { return keepsFactor_ ? factor_ : nullptr; }

 private:
  const TriMesh& disk_;
  std::vector<int> loop_;
  std::vector<int> interiorIndex_;
  Eigen::SparseMatrix<double> aBI_;
  Eigen::MatrixXd solveInterior(const Eigen::MatrixXd& rhs) const;
  /// Numbers the interior in its AMD order (A_II assembled as its lower
  /// triangle becomes the upper one).
  void renumberByOwnOrder(Eigen::SparseMatrix<double>& aII, std::vector<Eigen::Triplet<double>>& ii,
                          std::vector<Eigen::Triplet<double>>& bi);
  /// -(A_IB x_B): the interior's right-hand side from the boundary of `uv`.
  Eigen::MatrixXd boundaryPull(const std::vector<Eigen::Vector2d>& uv) const;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;  // orders the piece itself (AMD)
  // Upper: a column-major upper triangle is factorised in place, with no copy.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> presorted_;
  std::shared_ptr<InteriorFactor> factor_;  // AfterInside, OwnOrderKept
  bool keepsFactor_ = false;                // factor_ has its rows by mesh vertex
  // How the interior is numbered and which solver holds its factor.
  enum class Elimination { OwnOrder, SourceOrder, AfterInside, OwnOrderKept };
  Elimination elimination_ = Elimination::OwnOrder;
  int interiorCount_ = 0;
  Eigen::VectorXd length_;
  Eigen::MatrixXd tangent_;
  HalfCotangents halfCot_;  // 2 x boundary edges
};

/// The smallest change of `lengths`, weighted by 1 / length, that closes the
/// curve: sum_k l_k T_k = 0 (T: 2 x n tangents).
Eigen::VectorXd closeCurve(const Eigen::VectorXd& lengths, const Eigen::MatrixXd& tangents);

/// One piece on its own: FlatteningProblem + closeCurve + extend.
Flattening flattenLengthPreserving(const TriMesh& disk, const std::vector<int>& boundaryLoop,
                                   CutFrom cut = {});

}  // namespace plush
