#pragma once
// A sparse LDL^T factorisation that can start from the factorisation of its
// matrix's leading block. The seam removal tries many pieces that are one
// big piece it knows plus a small neighbour: in an order that puts the big
// piece's interior first, the first rows of the factor are the big piece's
// own (row k of an up-looking LDL^T reads only rows before it), so they are
// copied and only the rows after them are computed.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace plush {

class PrefixLdlt {
 public:
  /// Factorises the symmetric matrix whose upper triangle is `upper`
  /// (column k holds rows <= k), in the order of its rows. With `prefix`,
  /// the leading prefix->size() rows and columns are taken to be the
  /// matrix `prefix` factorised, and `upper`'s first prefix->size()
  /// columns are not read. False on a zero pivot or a prefix bigger than
  /// the matrix; the factor is then not to be used.
  bool factorize(const Eigen::SparseMatrix<double>& upper, const PrefixLdlt* prefix = nullptr);

  /// Solves A x = rhs.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

  int size() const { return static_cast<int>(diagonal_.size()); }
  /// Entries of L below its diagonal.
  long long nonZeros() const { return columnStart_.empty() ? 0 : columnStart_.back(); }

 private:
  std::vector<int> parent_;             // elimination tree, -1 at a root
  std::vector<long long> columnStart_;  // L in compressed columns, rows below the diagonal
  std::unique_ptr<int[]> rows_;
  std::unique_ptr<double[]> values_;
  std::vector<double> diagonal_;
};

}  // namespace plush
