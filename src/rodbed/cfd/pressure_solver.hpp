// The pressure equation of the PISO corrector: a symmetric 7-point system on the cell-centred
// grid, solved directly (a banded Cholesky factor, exact to round-off: the cheapest on grids as
// small as the paper's), by PCG with a geometric multigrid V-cycle over the run's threads
// (threaded_multigrid.hpp: larger grids in one process), or with hypre's structured interface
// (PCG preconditioned by PFMG multigrid: a grid cut over processes). The caller fills the
// coefficients.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"

#include "rodbed/case/gas_models.hpp"
#include "rodbed/cfd/threaded_multigrid.hpp"

namespace rodbed {

struct PressureSolveResult {
  int iterations = 0;
  double relative_residual = 0;  // ||b - A x||_2 / ||b||_2 as hypre reports it
};

class PressureSolver {
 public:
  // Coefficients of cell c: diag[c] p_c - sum_dir off[dir][c] p_nb = rhs[c], with dir in the
  // order -x, +x, -y, +y, -z, +z. Off-diagonal entries pointing out of the grid must be zero.
  struct System {
    std::vector<double> diag;
    std::array<std::vector<double>, 6> off;
    std::vector<double> rhs;
  };

  // The system over the cells this process owns (decomposition.owned_cells(), x fastest);
  // hypre's Struct interface takes that block as this process's box of one grid over comm's
  // processes (the decomposition's ranks). The direct method needs the whole grid in one process.
  PressureSolver(const Decomposition& decomposition, const Communicator& comm, double tolerance,
                 int max_iterations, PressureMethod method = PressureMethod::automatic);
  // The whole grid of `cells` in one process.
  PressureSolver(std::array<int, 3> cells, double tolerance, int max_iterations,
                 PressureMethod method = PressureMethod::automatic);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  // Takes the matrix of the system (diag and off; rhs is not used) and sets up the Krylov
  // solver and its multigrid preconditioner for it.
  void set_matrix(const System& system);
  // Solves with the matrix of the last set_matrix for right-hand side rhs, with x as the
  // initial guess; x is overwritten with the solution. Throws RunError when the relative
  // residual does not reach the tolerance or the input is not finite.
  // For the direct method `iterations` counts the triangular solves (one, plus one per step of
  // iterative refinement when round-off leaves the residual above the tolerance).
  PressureSolveResult solve(const std::vector<double>& rhs, std::vector<double>& x);

  bool direct() const { return direct_; }
  bool threaded() const { return threaded_ != nullptr; }
  // Band of the direct solver's factor for these cells: the product of the two smaller extents
  // (the largest is ordered slowest). The factor costs b^2 / 2 multiply-adds per cell. Per gas
  // step (two correctors) the direct solve was 5x faster than the multigrid at b = 36 (12 x 3 x
  // 120 cells), 1.4x faster at b = 72 (24 x 3 x 240), 1.1x slower at b = 108 (36 x 3 x 120) and
  // 2.3x slower at b = 144 (24 x 6 x 240) (BENCHMARKS.md).
  static std::size_t direct_band(std::array<int, 3> cells);
  // Whether PressureMethod::automatic takes the direct solver for this grid in one process.
  static bool direct_takes(std::array<int, 3> cells);
  static constexpr std::size_t kDirectBandLimit = 96;
  static constexpr double kDirectBytesLimit = 1024.0 * 1024.0 * 1024.0;

 private:
  struct Hypre;
  struct Direct;
  void set_direct_matrix(const System& system);
  PressureSolveResult solve_direct(const std::vector<double>& rhs, std::vector<double>& x);
  PressureSolveResult solve_multigrid(const std::vector<double>& rhs, std::vector<double>& x);
  std::array<int, 3> cells_;
  bool over_processes_ = false;  // hypre on every process of the run, not on this one alone
  Communicator comm_;            // the run's processes when over_processes_, else this one
  double tolerance_;
  int max_iterations_;
  bool direct_ = false;
  std::unique_ptr<Hypre> hypre_;
  std::unique_ptr<ThreadedMultigrid> threaded_;
  bool threaded_ready_ = false;
  std::unique_ptr<Direct> direct_state_;
};

}  // namespace rodbed
