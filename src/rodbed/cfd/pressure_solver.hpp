// The pressure equation of the PISO corrector: a symmetric 7-point system on the cell-centred
// grid, solved with hypre's structured interface (PCG preconditioned by PFMG multigrid).
// The caller fills the coefficients; this class only owns the hypre objects.
#pragma once

#include <array>
#include <memory>
#include <vector>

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

  PressureSolver(std::array<int, 3> cells, double tolerance, int max_iterations);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  // Takes the matrix of the system (diag and off; rhs is not used) and sets up the Krylov
  // solver and its multigrid preconditioner for it.
  void set_matrix(const System& system);
  // Solves with the matrix of the last set_matrix for right-hand side rhs, with x as the
  // initial guess; x is overwritten with the solution. Throws RunError when the relative
  // residual does not reach the tolerance or the input is not finite.
  PressureSolveResult solve(const std::vector<double>& rhs, std::vector<double>& x);

 private:
  struct Hypre;
  std::array<int, 3> cells_;
  double tolerance_;
  int max_iterations_;
  std::unique_ptr<Hypre> hypre_;
};

}  // namespace rodbed
