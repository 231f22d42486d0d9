#include "rodbed/cfd/pressure_solver.hpp"

#include <HYPRE_struct_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "rodbed/cfd/split_banded_cholesky.hpp"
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

// The banded factor (in two halves, one per thread), the order of the cells in it (the largest
// extent slowest, so that the band is the product of the two smaller ones) and a copy of the
// matrix for the residual.
struct PressureSolver::Direct {
  SplitBandedCholesky factor;
  std::vector<std::size_t> band_index;  // cell (x fastest) -> row of the factor
  System matrix;
  std::vector<double> work, residual;
  std::vector<double> row_squares;  // per row of nx cells, added in row order
};

namespace {
// Stencil entry 0 is the centre, 1..6 the neighbours -x, +x, -y, +y, -z, +z.
constexpr std::array<std::array<HYPRE_Int, 3>, 7> kOffsets{
    {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
}  // namespace

bool PressureSolver::direct_takes(std::array<int, 3> cells) {
  return direct_band(cells) <= kDirectBandLimit &&
         8.0 * static_cast<double>(direct_band(cells) + 1) * cells[0] * cells[1] * cells[2] <=
             kDirectBytesLimit;
}

std::size_t PressureSolver::direct_band(std::array<int, 3> cells) {
  std::sort(cells.begin(), cells.end());
  return static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]);
}

PressureSolver::PressureSolver(std::array<int, 3> cells, double tolerance, int max_iterations,
                               PressureMethod method)
    : PressureSolver(
          Decomposition::whole(Vec3::Zero(), Vec3(cells[0], cells[1], cells[2]), cells, 0.0),
          Communicator::single(), tolerance, max_iterations, method) {}

namespace {
MPI_Comm hypre_communicator(bool over_processes) {
  return over_processes ? MPI_COMM_WORLD : MPI_COMM_SELF;
}
}  // namespace

PressureSolver::PressureSolver(const Decomposition& decomposition, const Communicator& comm,
                               double tolerance, int max_iterations, PressureMethod method)
    : cells_(decomposition.grid_cells()),
      over_processes_(decomposition.ranks() > 1),
      comm_(decomposition.ranks() > 1 ? comm : Communicator::single()),
      tolerance_(tolerance),
      max_iterations_(max_iterations) {
  if (decomposition.ranks() != comm.size())
    throw std::logic_error("PressureSolver: the decomposition's ranks are not the communicator's");
  const std::array<int, 3> cells = cells_;
  const CellBlock& owned = decomposition.owned_cells();
  if (decomposition.ranks() > 1 && method == PressureMethod::direct)
    throw InputError("", "gas.pressure_solver",
                     "'direct' factors the whole grid in one process; use 'multigrid' (or "
                     "'auto') when the run is spread over processes");
  if (decomposition.ranks() > 1 && method == PressureMethod::threaded_multigrid)
    throw InputError("", "gas.pressure_solver",
                     "'threaded_multigrid' solves the whole grid in one process; use 'multigrid' "
                     "(or 'auto') when the run is spread over processes");
  direct_ = method == PressureMethod::direct || (method == PressureMethod::automatic &&
                                                 decomposition.ranks() == 1 && direct_takes(cells));
  // In one process the threaded V-cycle: its two correctors were 1.3x (1 thread) and 1.9x (2
  // threads) faster than hypre's serial PFMG on 24 x 6 x 240 cells (BENCHMARKS.md).
  if (method == PressureMethod::threaded_multigrid ||
      (method == PressureMethod::automatic && !direct_ && decomposition.ranks() == 1)) {
    threaded_ = std::make_unique<ThreadedMultigrid>(cells);
    return;
  }
  if (direct_) {
    direct_state_ = std::make_unique<Direct>();
    auto& d = *direct_state_;
    // Axes from the smallest extent (fastest in the factor) to the largest (slowest).
    std::array<std::size_t, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(),
                     [&](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
    std::array<std::size_t, 3> band_stride{};
    band_stride[axes[0]] = 1;
    band_stride[axes[1]] = static_cast<std::size_t>(cells[axes[0]]);
    band_stride[axes[2]] = band_stride[axes[1]] * static_cast<std::size_t>(cells[axes[1]]);
    const auto nx = static_cast<std::size_t>(cells[0]), ny = static_cast<std::size_t>(cells[1]),
               nz = static_cast<std::size_t>(cells[2]);
    d.band_index.resize(nx * ny * nz);
    for (std::size_t k = 0; k < nz; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i)
          d.band_index[i + nx * (j + ny * k)] =
              i * band_stride[0] + j * band_stride[1] + k * band_stride[2];
    return;
  }
  hypre_ = std::make_unique<Hypre>();
  const MPI_Comm hypre_comm = hypre_communicator(over_processes_);
  auto& h = *hypre_;
  for (std::size_t d = 0; d < 3; ++d) {
    h.lower[d] = owned.lo[d];
    h.upper[d] = owned.hi[d] - 1;
  }
  HYPRE_StructGridCreate(hypre_comm, 3, &h.grid);
  HYPRE_StructGridSetExtents(h.grid, h.lower.data(), h.upper.data());
  HYPRE_StructGridAssemble(h.grid);
  HYPRE_StructStencilCreate(3, 7, &h.stencil);
  for (HYPRE_Int e = 0; e < 7; ++e) {
    auto offset = kOffsets[static_cast<std::size_t>(e)];
    HYPRE_StructStencilSetElement(h.stencil, e, offset.data());
  }
  HYPRE_StructMatrixCreate(hypre_comm, h.grid, h.stencil, &h.matrix);
  HYPRE_StructMatrixInitialize(h.matrix);
  HYPRE_StructVectorCreate(hypre_comm, h.grid, &h.b);
  HYPRE_StructVectorInitialize(h.b);
  HYPRE_StructVectorCreate(hypre_comm, h.grid, &h.x);
  HYPRE_StructVectorInitialize(h.x);
}

PressureSolver::~PressureSolver() {
  if (!hypre_) return;  // direct or threaded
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
  const std::size_t n = system.diag.size();
  // Over processes, a bad cell of one process stops all of them here, before hypre's collective
  // set-up (where the others would wait for it).
  comm_.together([&] {
    for (std::size_t c = 0; c < n; ++c)
      if (!std::isfinite(system.diag[c]) || !(system.diag[c] > 0))
        throw RunError(
            fmt::format("gas pressure equation: non-positive or non-finite diagonal "
                        "{} in cell {}",
                        system.diag[c], c));
  });
  if (direct_) {
    set_direct_matrix(system);
    return;
  }
  if (threaded_) {
    threaded_->set_matrix(system.diag, system.off);
    threaded_ready_ = true;
    return;
  }
  auto& h = *hypre_;
  h.values.resize(7 * n);
  for (std::size_t c = 0; c < n; ++c) {
    h.values[7 * c] = system.diag[c];
    for (std::size_t dir = 0; dir < 6; ++dir) h.values[7 * c + 1 + dir] = -system.off[dir][c];
  }
  std::array<HYPRE_Int, 7> entries{0, 1, 2, 3, 4, 5, 6};
  HYPRE_StructMatrixSetBoxValues(h.matrix, h.lower.data(), h.upper.data(), 7, entries.data(),
                                 h.values.data());
  HYPRE_StructMatrixAssemble(h.matrix);

  if (h.pcg != nullptr) HYPRE_StructPCGDestroy(h.pcg);
  if (h.pfmg != nullptr) HYPRE_StructPFMGDestroy(h.pfmg);
  const MPI_Comm comm = hypre_communicator(over_processes_);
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

void PressureSolver::set_direct_matrix(const System& system) {
  auto& d = *direct_state_;
  const std::size_t n = system.diag.size();
  const auto nx = static_cast<std::size_t>(cells_[0]), ny = static_cast<std::size_t>(cells_[1]);
  const std::size_t band =
      std::max({d.band_index[std::min<std::size_t>(1, n - 1)], d.band_index[std::min(nx, n - 1)],
                d.band_index[std::min(nx * ny, n - 1)]});
  d.factor.reset(n, band);
  d.matrix.diag = system.diag;
  for (std::size_t dir = 0; dir < 6; ++dir) d.matrix.off[dir] = system.off[dir];
  // The lower triangle: each cell's -x, -y, -z neighbours come before it in any axis order.
  // Every entry has one cell that writes it, so the cells fill it over the threads.
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  const auto cells = static_cast<long long>(n);
#pragma omp parallel for schedule(static)
  for (long long cc = 0; cc < cells; ++cc) {
    const auto c = static_cast<std::size_t>(cc);
    const std::size_t p = d.band_index[c];
    d.factor.lower(p, p) = system.diag[c];
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const double coef = system.off[2 * axis][c];
      if (coef != 0) d.factor.lower(p, d.band_index[c - stride[axis]]) = -coef;
    }
  }
  if (!d.factor.factor())
    throw RunError(
        "gas pressure equation: the matrix is not positive definite (its banded Cholesky "
        "factor has a non-positive pivot); the gas state is not physical");
}

PressureSolveResult PressureSolver::solve_direct(const std::vector<double>& rhs,
                                                 std::vector<double>& x) {
  auto& d = *direct_state_;
  const std::size_t n = rhs.size();
  const auto nx = static_cast<std::size_t>(cells_[0]), ny = static_cast<std::size_t>(cells_[1]);
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  const auto& m = d.matrix;
  // Norms from the rows' sums of squares, the rows over threads and their sums added in row
  // order: the same bits on any number of threads.
  const auto rows = static_cast<long long>(n / nx);
  d.row_squares.resize(static_cast<std::size_t>(rows));
  const auto total_of_rows = [&] {
    double total = 0;
    for (const double s : d.row_squares) total += s;
    return total;
  };
  auto residual_norm = [&]() {
#pragma omp parallel for schedule(static)
    for (long long row = 0; row < rows; ++row) {
      double squares = 0;
      const std::size_t first = static_cast<std::size_t>(row) * nx;
      for (std::size_t c = first; c < first + nx; ++c) {
        double ax = m.diag[c] * x[c];
        for (std::size_t dir = 0; dir < 6; ++dir) {
          const double coef = m.off[dir][c];
          if (coef == 0) continue;
          const std::size_t nb = dir % 2 == 0 ? c - stride[dir / 2] : c + stride[dir / 2];
          ax -= coef * x[nb];
        }
        d.residual[c] = rhs[c] - ax;
        squares += d.residual[c] * d.residual[c];
      }
      d.row_squares[static_cast<std::size_t>(row)] = squares;
    }
    return std::sqrt(total_of_rows());
  };
#pragma omp parallel for schedule(static)
  for (long long row = 0; row < rows; ++row) {
    double squares = 0;
    const std::size_t first = static_cast<std::size_t>(row) * nx;
    for (std::size_t c = first; c < first + nx; ++c) squares += rhs[c] * rhs[c];
    d.row_squares[static_cast<std::size_t>(row)] = squares;
  }
  const double rhs_norm = std::sqrt(total_of_rows());
  d.residual.resize(n);
  d.work.resize(n);
  PressureSolveResult result;
  if (rhs_norm == 0) {
    std::fill(x.begin(), x.end(), 0.0);
    return result;
  }
  // x = A^-1 rhs, then refinement steps x += A^-1 (rhs - A x) while round-off leaves the
  // residual above the tolerance.
  const auto cells = static_cast<long long>(n);
  for (int solves = 1; solves <= std::min(max_iterations_, 4); ++solves) {
    const std::vector<double>& from = solves == 1 ? rhs : d.residual;
#pragma omp parallel for schedule(static)
    for (long long cc = 0; cc < cells; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      d.work[d.band_index[c]] = from[c];
    }
    d.factor.solve(d.work);
#pragma omp parallel for schedule(static)
    for (long long cc = 0; cc < cells; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      x[c] = (solves == 1 ? 0.0 : x[c]) + d.work[d.band_index[c]];  // from x = 0
    }
    result.iterations = solves;
    result.relative_residual = residual_norm() / rhs_norm;
    if (result.relative_residual <= tolerance_) break;
  }
  return result;
}

PressureSolveResult PressureSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  if (direct_) {
    if (direct_state_->factor.size() == 0)
      throw RunError("gas pressure solve called before set_matrix");
  } else if (threaded_ ? !threaded_ready_ : hypre_->pcg == nullptr) {
    throw RunError("gas pressure solve called before set_matrix");
  }
  comm_.together([&] {  // all processes stop together (see set_matrix)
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
  });
  PressureSolveResult result;
  if (direct_) {
    result = solve_direct(rhs, x);
  } else if (threaded_) {
    const MultigridResult r = threaded_->solve(rhs, x, tolerance_, max_iterations_);
    result.iterations = r.iterations;
    result.relative_residual = r.relative_residual;
  } else {
    result = solve_multigrid(rhs, x);
  }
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

PressureSolveResult PressureSolver::solve_multigrid(const std::vector<double>& rhs,
                                                    std::vector<double>& x) {
  auto& h = *hypre_;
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
  return result;
}

}  // namespace rodbed
