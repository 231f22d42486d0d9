// The banded Cholesky factor of banded_cholesky.hpp taken in two halves that two threads factor
// and solve at once: one level of nested dissection (George, SIAM J. Numer. Anal. 10 (1973)
// 345-363). Rows more than `bandwidth` apart never meet, so the `bandwidth` rows in the middle
// (the separator) cut the matrix into a lower half and an upper half that do not touch; each is
// a banded matrix of its own, and only the separator's dense b x b Schur complement joins them.
// The upper half is numbered backwards, so that both halves meet the separator in their last b
// rows: eliminating a half then leaves its coupling block b x b (no fill beyond it), and the
// split costs about 4 b^3 multiply-adds more than one band. The factor is exact to round-off as
// one band's is; its bits differ from one band's, and do not depend on the number of threads.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rodbed/cfd/banded_cholesky.hpp"

namespace rodbed {

class SplitBandedCholesky {
 public:
  // Sets the size and clears every entry to zero. Below three bands of rows there is nothing
  // worth splitting: the matrix is factored as one band.
  void reset(std::size_t n, std::size_t bandwidth);
  std::size_t size() const { return n_; }
  std::size_t bandwidth() const { return b_; }
  bool is_split() const { return split_; }

  // Entry A(i, j) of the lower triangle, i - bandwidth <= j <= i; set before factor(). Inline:
  // the pressure solver sets four per cell.
  double& lower(std::size_t i, std::size_t j);

  // Replaces the matrix by its factor. Returns false (the factor is then unusable) when a pivot
  // is not positive: the matrix is not positive definite.
  bool factor();
  // Solves A x = rhs in place (rhs in, x out).
  void solve(std::vector<double>& x);

 private:
  // Half h's row for the matrix's row i: the lower half keeps the order, the upper reverses it.
  std::size_t upper_row(std::size_t i) const { return n_ - 1 - i; }
  // Runs work(0) and work(1), on two threads where more than one is available.
  template <class Work>
  void for_both_halves(const Work& work);

  std::size_t n_ = 0;
  std::size_t b_ = 0;
  bool split_ = false;
  std::size_t separator_begin_ = 0;  // the separator's rows are [begin, begin + b)
  std::array<BandedCholesky, 2> halves_;
  std::array<std::size_t, 2> half_rows_{};
  // coupling_[h][r * b + k] = A(row m_h - b + r of half h, separator row k); after factor(),
  // W_h = T_h^-1 of it, with T_h the last b x b block of half h's factor.
  std::array<std::vector<double>, 2> coupling_;
  // The separator's lower triangle, row-major b x b; after factor(), the factor of its Schur
  // complement A_SS - W_0^T W_0 - W_1^T W_1.
  std::vector<double> separator_;
  std::array<std::vector<double>, 2> schur_share_;  // W_h^T W_h, lower triangle
  std::vector<double> upper_half_values_, separator_values_;
};

inline double& SplitBandedCholesky::lower(std::size_t i, std::size_t j) {
  if (!split_) return halves_[0].lower(i, j);
  const std::size_t s = separator_begin_, b = b_;
  if (i < s) return halves_[0].lower(i, j);
  if (i < s + b) {
    const std::size_t k = i - s;
    if (j >= s) return separator_[k * b + (j - s)];
    // Row j of the lower half lies in its last b rows, since i - j <= b.
    return coupling_[0][(j - (s - b)) * b + k];
  }
  // The upper half, numbered backwards: A(i, j) is its entry (row(j), row(i)).
  if (j >= s + b) return halves_[1].lower(upper_row(j), upper_row(i));
  return coupling_[1][(upper_row(i) - (half_rows_[1] - b)) * b + (j - s)];
}

}  // namespace rodbed
