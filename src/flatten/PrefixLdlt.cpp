#include "flatten/PrefixLdlt.h"

#include <algorithm>
#include <cmath>

namespace plush {

// Tim Davis's LDL (the algorithm of Eigen's SimplicialLDLT): the elimination
// tree and column counts row by row, then each row of L by a sparse
// triangular solve along the tree.
bool PrefixLdlt::factorize(const Eigen::SparseMatrix<double>& upper, const PrefixLdlt* prefix) {
  const int n = static_cast<int>(upper.cols());
  const int m = prefix ? prefix->size() : 0;
  if (m > n) return false;
  const int* ap = upper.outerIndexPtr();
  const int* ai = upper.innerIndexPtr();
  const double* ax = upper.valuePtr();
  const int* nnzPerColumn = upper.isCompressed() ? nullptr : upper.innerNonZeroPtr();
  auto columnEnd = [&](int k) { return nnzPerColumn ? ap[k] + nnzPerColumn[k] : ap[k + 1]; };

  // Symbolic: the prefix's tree and counts, extended by the rows after it.
  parent_.assign(n, -1);
  std::vector<long long> count(n, 0);
  std::vector<int> flag(n, -1);
  for (int j = 0; j < m; ++j) {
    parent_[j] = prefix->parent_[j];
    count[j] = prefix->columnStart_[j + 1] - prefix->columnStart_[j];
  }
  for (int k = m; k < n; ++k) {
    flag[k] = k;
    for (int p = ap[k]; p < columnEnd(k); ++p)
      for (int i = ai[p]; i < k && flag[i] != k; i = parent_[i]) {
        if (parent_[i] < 0) parent_[i] = k;
        ++count[i];
        flag[i] = k;
      }
  }
  columnStart_.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) columnStart_[j + 1] = columnStart_[j] + count[j];
  // Left uninitialised: every entry is written below, and zero-filling the
  // big trials' factors would cost a noticeable share of a pattern.
  rows_.reset(new int[columnStart_[n]]);
  values_.reset(new double[columnStart_[n]]);
  diagonal_.assign(n, 0.0);

  // Numeric: the prefix's columns copied; `filled` counts each column's rows so far.
  std::vector<long long> filled(n, 0);
  for (int j = 0; j < m; ++j) {
    const long long from = prefix->columnStart_[j], length = prefix->columnStart_[j + 1] - from;
    std::copy_n(prefix->rows_.get() + from, length, rows_.get() + columnStart_[j]);
    std::copy_n(prefix->values_.get() + from, length, values_.get() + columnStart_[j]);
    filled[j] = length;
    diagonal_[j] = prefix->diagonal_[j];
  }
  std::vector<double> y(n, 0.0);
  std::vector<int> pattern(n);
  std::fill(flag.begin(), flag.end(), -1);
  for (int k = m; k < n; ++k) {
    int top = n;
    flag[k] = k;
    for (int p = ap[k]; p < columnEnd(k); ++p) {
      int i = ai[p];
      if (i > k) continue;
      y[i] += ax[p];
      int length = 0;
      for (; flag[i] != k; i = parent_[i]) {
        pattern[length++] = i;
        flag[i] = k;
      }
      while (length > 0) pattern[--top] = pattern[--length];
    }
    double d = y[k];
    y[k] = 0.0;
    for (; top < n; ++top) {
      const int i = pattern[top];
      const double yi = y[i];
      y[i] = 0.0;
      const long long begin = columnStart_[i], end = begin + filled[i];
      for (long long p = begin; p < end; ++p) y[rows_[p]] -= values_[p] * yi;
      const double lki = yi / diagonal_[i];
      d -= lki * yi;
      rows_[end] = k;
      values_[end] = lki;
      ++filled[i];
    }
    if (d == 0.0 || !std::isfinite(d)) return false;
    diagonal_[k] = d;
  }
  return true;
}

Eigen::MatrixXd PrefixLdlt::solve(const Eigen::MatrixXd& rhs) const {
  const int n = size();
  Eigen::MatrixXd x = rhs;
  // Two columns (the extension and the ARAP steps) in one pass over L, which
  // is read from memory three times per solve; any other count one by one.
  int c = 0;
  for (; c + 1 < x.cols(); c += 2) {
    double* a = x.col(c).data();
    double* b = x.col(c + 1).data();
    for (int j = 0; j < n; ++j) {
      const double aj = a[j], bj = b[j];
      for (long long p = columnStart_[j]; p < columnStart_[j + 1]; ++p) {
        const int i = rows_[p];
        a[i] -= values_[p] * aj;
        b[i] -= values_[p] * bj;
      }
    }
    for (int j = 0; j < n; ++j) {
      a[j] /= diagonal_[j];
      b[j] /= diagonal_[j];
    }
    for (int j = n - 1; j >= 0; --j) {
      double aj = a[j], bj = b[j];
      for (long long p = columnStart_[j]; p < columnStart_[j + 1]; ++p) {
        aj -= values_[p] * a[rows_[p]];
        bj -= values_[p] * b[rows_[p]];
      }
      a[j] = aj;
      b[j] = bj;
    }
  }
  for (; c < x.cols(); ++c) {
    double* v = x.col(c).data();
    for (int j = 0; j < n; ++j) {
      const double vj = v[j];
      if (vj != 0.0)
        for (long long p = columnStart_[j]; p < columnStart_[j + 1]; ++p) v[rows_[p]] -= values_[p] * vj;
    }
    for (int j = 0; j < n; ++j) v[j] /= diagonal_[j];
    for (int j = n - 1; j >= 0; --j) {
      double vj = v[j];
      for (long long p = columnStart_[j]; p < columnStart_[j + 1]; ++p) vj -= values_[p] * v[rows_[p]];
      v[j] = vj;
    }
  }
  return x;
}

}  // namespace plush
