#include "rodbed/cfd/split_banded_cholesky.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace rodbed {

template <class Work>
void SplitBandedCholesky::for_both_halves(const Work& work) {
  const bool two_threads = omp_get_max_threads() > 1 && !omp_in_parallel();
#pragma omp parallel for num_threads(2) schedule(static, 1) if (two_threads)
  for (int h = 0; h < 2; ++h) work(static_cast<std::size_t>(h));
}

void SplitBandedCholesky::reset(std::size_t n, std::size_t bandwidth) {
  n_ = n;
  b_ = std::min(bandwidth, n == 0 ? 0 : n - 1);
  split_ = b_ > 0 && n_ >= 3 * b_;
  if (!split_) {
    halves_[0].reset(n_, b_);
    half_rows_ = {n_, 0};
    return;
  }
  separator_begin_ = (n_ - b_) / 2;
  half_rows_ = {separator_begin_, n_ - separator_begin_ - b_};
  // Each thread clears the half it will factor: clearing the band costs as much as a solve.
  for_both_halves([&](std::size_t h) {
    halves_[h].reset(half_rows_[h], b_);
    coupling_[h].assign(b_ * b_, 0.0);
    schur_share_[h].assign(b_ * b_, 0.0);
  });
  separator_.assign(b_ * b_, 0.0);
  upper_half_values_.resize(half_rows_[1]);
  separator_values_.resize(b_);
}

bool SplitBandedCholesky::factor() {
  if (!split_) return halves_[0].factor();
  const std::size_t b = b_;
  std::array<bool, 2> positive{false, false};
  for_both_halves([&](std::size_t h) {
    BandedCholesky& half = halves_[h];
    if (!half.factor()) return;
    positive[h] = true;
    // W = T^-1 E by forward substitution, column by column of the separator: the half's
    // earlier rows see a zero right-hand side, so only its last b rows take part.
    const std::size_t first = half_rows_[h] - b;
    std::vector<double>& w = coupling_[h];
    for (std::size_t r = 0; r < b; ++r) {
      double* out = &w[r * b];
      for (std::size_t c = 0; c < r; ++c) {
        const double t = half.factor_entry(first + r, first + c);
        const double* row_c = &w[c * b];
        for (std::size_t k = 0; k < b; ++k) out[k] -= t * row_c[k];
      }
      const double inverse = 1.0 / half.factor_entry(first + r, first + r);
      for (std::size_t k = 0; k < b; ++k) out[k] *= inverse;
    }
    // This half's share W^T W of the Schur complement, lower triangle, row by row of W.
    std::vector<double>& share = schur_share_[h];
    for (std::size_t r = 0; r < b; ++r) {
      const double* w_r = &w[r * b];
      for (std::size_t k1 = 0; k1 < b; ++k1) {
        double* row = &share[k1 * b];
        const double w_rk1 = w_r[k1];
        for (std::size_t k2 = 0; k2 <= k1; ++k2) row[k2] += w_rk1 * w_r[k2];
      }
    }
  });
  if (!positive[0] || !positive[1]) return false;
  // The Schur complement A_SS - W_0^T W_0 - W_1^T W_1, then its dense Cholesky factor in place.
  for (std::size_t e = 0; e < b * b; ++e) separator_[e] -= schur_share_[0][e] + schur_share_[1][e];
  for (std::size_t j = 0; j < b; ++j) {
    double pivot = separator_[j * b + j];
    for (std::size_t c = 0; c < j; ++c) pivot -= separator_[j * b + c] * separator_[j * b + c];
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    const double diagonal = std::sqrt(pivot);
    separator_[j * b + j] = diagonal;
    for (std::size_t i = j + 1; i < b; ++i) {
      double entry = separator_[i * b + j];
      for (std::size_t c = 0; c < j; ++c) entry -= separator_[i * b + c] * separator_[j * b + c];
      separator_[i * b + j] = entry / diagonal;
    }
  }
  return true;
}

void SplitBandedCholesky::solve(std::vector<double>& x) {
  if (!split_) {
    halves_[0].solve(x);
    return;
  }
  const std::size_t s = separator_begin_, b = b_;
  const std::array<double*, 2> values{x.data(), upper_half_values_.data()};
  for_both_halves([&](std::size_t h) {
    if (h == 1)
      for (std::size_t q = 0; q < half_rows_[1]; ++q) values[1][q] = x[upper_row(q)];
    halves_[h].solve_lower(values[h]);
  });
  // The separator: its right-hand side less both halves' shares, then L_S L_S^T x_S = it.
  std::vector<double>& xs = separator_values_;
  for (std::size_t k = 0; k < b; ++k) xs[k] = x[s + k];
  for (std::size_t h = 0; h < 2; ++h) {
    const double* tail = values[h] + (half_rows_[h] - b);
    for (std::size_t r = 0; r < b; ++r)
      for (std::size_t k = 0; k < b; ++k) xs[k] -= coupling_[h][r * b + k] * tail[r];
  }
  for (std::size_t i = 0; i < b; ++i) {
    double v = xs[i];
    for (std::size_t c = 0; c < i; ++c) v -= separator_[i * b + c] * xs[c];
    xs[i] = v / separator_[i * b + i];
  }
  for (std::size_t i = b; i-- > 0;) {
    double v = xs[i];
    for (std::size_t r = i + 1; r < b; ++r) v -= separator_[r * b + i] * xs[r];
    xs[i] = v / separator_[i * b + i];
  }
  for_both_halves([&](std::size_t h) {
    double* tail = values[h] + (half_rows_[h] - b);
    for (std::size_t r = 0; r < b; ++r) {
      double share = 0;
      for (std::size_t k = 0; k < b; ++k) share += coupling_[h][r * b + k] * xs[k];
      tail[r] -= share;
    }
    halves_[h].solve_upper(values[h]);
    if (h == 1)
      for (std::size_t q = 0; q < half_rows_[1]; ++q) x[upper_row(q)] = values[1][q];
  });
  for (std::size_t k = 0; k < b; ++k) x[s + k] = xs[k];
}

}  // namespace rodbed
