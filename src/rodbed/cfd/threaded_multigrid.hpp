// PCG preconditioned by a geometric multigrid V-cycle, over OpenMP threads, for the pressure
// equation of one process (pressure_solver.hpp's System, x fastest). hypre's PFMG, which the
// run uses over processes, is serial within a process: on the 24 x 6 x 240 grid it was 70-84 %
// of the gas step, and the gas could not use a second thread (BENCHMARKS.md).
//
// Coarse levels aggregate 2 x 2 x 2 cells (1 along an axis of one cell) with the Galerkin
// operator of piecewise-constant interpolation, A_c = P^T A P, itself a 7-point operator (a
// sum of the fine couplings across each coarse face; couplings inside an aggregate cancel from
// its diagonal). The smoother is red-black Gauss-Seidel, red then black before the coarse
// correction and black then red after it, so that the V-cycle is a symmetric positive-definite
// preconditioner (Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., sections 9.2 and
// 13.4); the coarsest level is solved by a banded Cholesky factor. The matrix is symmetric, so
// each level keeps only the couplings to the lower neighbours: the coupling of cell c to c + s
// along an axis of stride s is that of c + s to c (the pressure equation sets both from the
// same face; P^T A P keeps the symmetry bit for bit): three coefficient arrays per level, not
// six. Every sum runs in a fixed order (dot products by z-plane, then the planes in order), so
// the bits do not depend on the thread count.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rodbed/cfd/banded_cholesky.hpp"

namespace rodbed {

struct MultigridResult {
  int iterations = 0;
  double relative_residual = 0;  // ||b - A x|| / ||b||
};

class ThreadedMultigrid {
 public:
  // Cells of the grid, x fastest. diag and off as PressureSolver::System: diag[c] x_c -
  // sum_dir off[dir][c] x_nb, dir in the order -x, +x, -y, +y, -z, +z. The matrix must be
  // symmetric (off[+d][c] == off[-d][c + s_d]); only the -x, -y, -z couplings are read.
  explicit ThreadedMultigrid(std::array<int, 3> cells);
  void set_matrix(const std::vector<double>& diag, const std::array<std::vector<double>, 6>& off);
  // PCG from x until ||b - A x|| <= tolerance ||b|| or max_iterations.
  MultigridResult solve(const std::vector<double>& b, std::vector<double>& x, double tolerance,
                        int max_iterations);
  [[nodiscard]] std::size_t levels() const { return levels_.size(); }

 private:
  struct Level {
    std::array<int, 3> n{};
    std::array<int, 3> ratio{1, 1, 1};  // aggregation to the next level, per axis
    std::vector<double> diag, inverse_diag;
    // lower[d][c]: the coupling of cell c to its -d neighbour (0 at the low end of axis d); one
    // entry past the last cell, 0, so that the +x coupling of every cell is lower[0][c + 1].
    std::array<std::vector<double>, 3> lower;
    std::vector<double> x, b, r;
    bool shared = false;  // its loops over the planes shared by the solve's threads
    [[nodiscard]] std::size_t cells() const {
      return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) *
             static_cast<std::size_t>(n[2]);
    }
  };
  static std::size_t plane_cells(const Level& l);
  void coarsen(std::size_t level);
  void smooth(const Level& l, double* x, const double* b, int colour) const;
  void smooth_from_zero(const Level& l, double* x, const double* b) const;
  void residual_plane(const Level& l, const double* x, const double* b, double* r, int k) const;
  void restrict_residual(std::size_t level, const double* x, const double* b);
  void vcycle(std::size_t level, double* x, const double* b);
  // a . b over the fine level, its plane sums in PLANE_SUMS (one array per use, so that no
  // thread writes the sums another may still be adding)
  double dot(const double* a, const double* b, std::vector<double>& plane_sums);
  MultigridResult pcg(const double* b, double* x, double tolerance, int max_iterations);

  std::vector<Level> levels_;
  BandedCholesky coarsest_;
  std::vector<double> zero_row_;  // the coupling of a row at the high end of y or z to beyond
  std::vector<double> r_, z_, p_, q_;
  std::array<std::vector<double>, 4> plane_sums_;  // of b . b, r . r, p . q, r . z
};

}  // namespace rodbed
