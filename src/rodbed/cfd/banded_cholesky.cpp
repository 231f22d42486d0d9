#include "rodbed/cfd/banded_cholesky.hpp"

#include <algorithm>
#include <cmath>

namespace rodbed {

void BandedCholesky::reset(std::size_t n, std::size_t bandwidth) {
  n_ = n;
  b_ = std::min(bandwidth, n == 0 ? 0 : n - 1);
  columns_.assign(n_ * (b_ + 1), 0.0);
  inverse_diagonal_.assign(n_, 0.0);
}

// Right-looking, column by column: take the pivot, scale the column below it, and subtract its
// outer product from the (b x b) triangle that follows; every update is a contiguous axpy.
bool BandedCholesky::factor() {
  const std::size_t w = b_ + 1;
  for (std::size_t j = 0; j < n_; ++j) {
    double* col_j = &columns_[j * w];
    const double pivot = col_j[0];
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    col_j[0] = std::sqrt(pivot);
    const double inverse = 1.0 / col_j[0];
    inverse_diagonal_[j] = inverse;
    const std::size_t below = std::min(b_, n_ - 1 - j);
    for (std::size_t t = 1; t <= below; ++t) col_j[t] *= inverse;
    for (std::size_t t = 1; t <= below; ++t) {
      // Column k = j + t, rows k .. j + below: A(i, k) -= L(i, j) L(k, j).
      const double l_kj = col_j[t];
      double* col_k = &columns_[(j + t) * w];
      const double* l_ij = col_j + t;
      const std::size_t length = below - t + 1;
#pragma omp simd
      for (std::size_t s = 0; s < length; ++s) col_k[s] -= l_kj * l_ij[s];
    }
  }
  return true;
}

void BandedCholesky::solve(std::vector<double>& x) const {
  solve_lower(x.data());
  solve_upper(x.data());
}

void BandedCholesky::solve_lower(double* x) const {
  const std::size_t w = b_ + 1;
  // Forward, L y = rhs, by columns: y_j, then remove its share from the rows below.
  for (std::size_t j = 0; j < n_; ++j) {
    const double* col_j = &columns_[j * w];
    const std::size_t below = std::min(b_, n_ - 1 - j);
    const double y = x[j] * inverse_diagonal_[j];
    x[j] = y;
    double* rest = &x[j];
#pragma omp simd
    for (std::size_t t = 1; t <= below; ++t) rest[t] -= col_j[t] * y;
  }
}

void BandedCholesky::solve_upper(double* x) const {
  const std::size_t w = b_ + 1;
  // Backward, L^T x = y: row j of L^T is column j of L, so x_j takes a dot product of that
  // column with the x below it. Two columns at a time: column j - 1's product over rows j + 1
  // and below does not wait for x_j, so both products are in flight at once (one alone waits
  // on its additions' latency); its row-j term is added once x_j is known.
  auto column_dot = [&](std::size_t j, std::size_t from) {
    const double* col_j = &columns_[j * w];
    const std::size_t below = std::min(b_, n_ - 1 - j);
    const double* rest = &x[j];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (std::size_t t = from; t <= below; ++t) sum += col_j[t] * rest[t];
    return sum;
  };
  std::size_t j = n_;
  for (; j >= 2; j -= 2) {
    const std::size_t hi = j - 1, lo = j - 2;
    const double sum_hi = column_dot(hi, 1);
    const double sum_lo = column_dot(lo, 2);
    x[hi] = (x[hi] - sum_hi) * inverse_diagonal_[hi];
    const double l_hi_lo = b_ >= 1 ? columns_[lo * w + 1] : 0.0;
    x[lo] = (x[lo] - (sum_lo + l_hi_lo * x[hi])) * inverse_diagonal_[lo];
  }
  if (j == 1) x[0] = (x[0] - column_dot(0, 1)) * inverse_diagonal_[0];
}

}  // namespace rodbed
