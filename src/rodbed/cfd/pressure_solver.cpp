#include "rodbed/cfd/pressure_solver.hpp"

#include <HYPRE_struct_ls.h>
#include <mpi.h>

#include <cmath>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"

namespace rodbed {

// The grid, stencil, matrix and vectors live as long as the solver; the Krylov solver and its
// multigrid preconditioner are set up again for every solve because the coefficients change.
struct PressureSolver::Hypre {
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix matrix = nullptr;
  HYPRE_StructVector b = nullptr;
  HYPRE_StructVector x = nullptr;
  std::array<HYPRE_Int, 3> lower{0, 0, 0};
  std::array<HYPRE_Int, 3> upper{0, 0, 0};
  HYPRE_StructSolver pcg = nullptr;
  HYPRE_StructSolver pfmg = nullptr;
  std::vector<double> values, rhs;
};

namespace {
// Stencil entry 0 is the centre, 1..6 the neighbours -x, +x, -y, +y, -z, +z.
constexpr std::array<std::array<HYPRE_Int, 3>, 7> kOffsets{
    {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
}  // namespace

PressureSolver::PressureSolver(std::array<int, 3> cells, double tolerance, int max_iterations)
    : cells_(cells),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      hypre_(std::make_unique<Hypre>()) {
  // Each rank solves the whole (small) gas grid on its own.
  const MPI_Comm comm = MPI_COMM_SELF;
  auto& h = *hypre_;
  for (int d = 0; d < 3; ++d)
    h.upper[static_cast<std::size_t>(d)] = cells[static_cast<std::size_t>(d)] - 1;
  HYPRE_StructGridCreate(comm, 3, &h.grid);
  HYPRE_StructGridSetExtents(h.grid, h.lower.data(), h.upper.data());
  HYPRE_StructGridAssemble(h.grid);
  HYPRE_StructStencilCreate(3, 7, &h.stencil);
  for (HYPRE_Int e = 0; e < 7; ++e) {
    auto offset = kOffsets[static_cast<std::size_t>(e)];
    HYPRE_StructStencilSetElement(h.stencil, e, offset.data());
  }
  HYPRE_StructMatrixCreate(comm, h.grid, h.stencil, &h.matrix);
  HYPRE_StructMatrixInitialize(h.matrix);
  HYPRE_StructVectorCreate(comm, h.grid, &h.b);
  HYPRE_StructVectorInitialize(h.b);
  HYPRE_StructVectorCreate(comm, h.grid, &h.x);
  HYPRE_StructVectorInitialize(h.x);
}

PressureSolver::~PressureSolver() {
  auto& h = *hypre_;
  if (h.pcg != nullptr) HYPRE_StructPCGDestroy(h.pcg);
  if (h.pfmg != nullptr) HYPRE_StructPFMGDestroy(h.pfmg);
  HYPRE_StructVectorDestroy(h.x);
  HYPRE_StructVectorDestroy(h.b);
  HYPRE_StructMatrixDestroy(h.matrix);
  HYPRE_StructStencilDestroy(h.stencil);
  HYPRE_StructGridDestroy(h.grid);
}

void PressureSolver::set_matrix(const System& system) {
  auto& h = *hypre_;
  const std::size_t n = system.diag.size();
  h.values.resize(7 * n);
  for (std::size_t c = 0; c < n; ++c) {
    if (!std::isfinite(system.diag[c]) || !(system.diag[c] > 0))
      throw RunError(
          fmt::format("gas pressure equation: non-positive or non-finite diagonal "
                      "{} in cell {}",
                      system.diag[c], c));
    h.values[7 * c] = system.diag[c];
    for (std::size_t dir = 0; dir < 6; ++dir) h.values[7 * c + 1 + dir] = -system.off[dir][c];
  }
  std::array<HYPRE_Int, 7> entries{0, 1, 2, 3, 4, 5, 6};
  HYPRE_StructMatrixSetBoxValues(h.matrix, h.lower.data(), h.upper.data(), 7, entries.data(),
                                 h.values.data());
  HYPRE_StructMatrixAssemble(h.matrix);

  if (h.pcg != nullptr) HYPRE_StructPCGDestroy(h.pcg);
  if (h.pfmg != nullptr) HYPRE_StructPFMGDestroy(h.pfmg);
  const MPI_Comm comm = MPI_COMM_SELF;
  HYPRE_StructPCGCreate(comm, &h.pcg);
  HYPRE_StructPCGSetTol(h.pcg, tolerance_);
  HYPRE_StructPCGSetMaxIter(h.pcg, max_iterations_);
  HYPRE_StructPCGSetTwoNorm(h.pcg, 1);
  HYPRE_StructPCGSetRelChange(h.pcg, 0);
  HYPRE_StructPCGSetLogging(h.pcg, 1);
  HYPRE_StructPFMGCreate(comm, &h.pfmg);
  HYPRE_StructPFMGSetMaxIter(h.pfmg, 1);
  HYPRE_StructPFMGSetTol(h.pfmg, 0.0);
  HYPRE_StructPFMGSetZeroGuess(h.pfmg);
  HYPRE_StructPFMGSetRelaxType(h.pfmg, 2);  // symmetric red/black Gauss-Seidel (PCG needs symmetry)
  HYPRE_StructPFMGSetNumPreRelax(h.pfmg, 1);
  HYPRE_StructPFMGSetNumPostRelax(h.pfmg, 1);
  HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, h.pfmg);
  HYPRE_StructPCGSetup(h.pcg, h.matrix, h.b, h.x);
}

PressureSolveResult PressureSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  auto& h = *hypre_;
  if (h.pcg == nullptr) throw RunError("gas pressure solve called before set_matrix");
  double rhs_squares = 0, x_squares = 0;
  for (std::size_t c = 0; c < rhs.size(); ++c) {
    if (!std::isfinite(rhs[c]) || !std::isfinite(x[c]))
      throw RunError(
          fmt::format("gas pressure equation: non-finite right-hand side or initial "
                      "pressure in cell {}",
                      c));
    rhs_squares += rhs[c] * rhs[c];
    x_squares += x[c] * x[c];
  }
  // hypre's PCG starts from these norms; an overflowing one ends in its own error dump.
  if (!std::isfinite(rhs_squares) || !std::isfinite(x_squares))
    throw RunError(
        "gas pressure equation: the right-hand side or the pressure is too large to solve (its "
        "norm overflows); the gas state is not physical");
  h.rhs = rhs;  // hypre takes non-const pointers
  HYPRE_StructVectorSetBoxValues(h.b, h.lower.data(), h.upper.data(), h.rhs.data());
  HYPRE_StructVectorAssemble(h.b);
  HYPRE_StructVectorSetBoxValues(h.x, h.lower.data(), h.upper.data(), x.data());
  HYPRE_StructVectorAssemble(h.x);
  HYPRE_StructPCGSolve(h.pcg, h.matrix, h.b, h.x);
  PressureSolveResult result;
  HYPRE_Int iterations = 0;
  HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
  HYPRE_StructPCGGetFinalRelativeResidualNorm(h.pcg, &result.relative_residual);
  result.iterations = static_cast<int>(iterations);
  HYPRE_ClearAllErrors();  // a "not converged" flag is judged below, not by hypre
  HYPRE_StructVectorGetBoxValues(h.x, h.lower.data(), h.upper.data(), x.data());
  bool finite = true;
  for (const double v : x) finite = finite && std::isfinite(v);
  if (!finite || !(result.relative_residual <= tolerance_)) {
    throw RunError(fmt::format(
        "gas pressure solve did not converge: relative residual {:.3e} after {} iterations "
        "(gas.solver_tolerance {:.1e}, gas.solver_max_iterations {}){}",
        result.relative_residual, result.iterations, tolerance_, max_iterations_,
        finite ? "" : "; the pressure is not finite"));
  }
  return result;
}

}  // namespace rodbed
