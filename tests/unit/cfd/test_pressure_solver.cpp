// The pressure equation's two solvers: the banded Cholesky factor against a dense elimination,
// and the direct and multigrid pressure solvers against each other on variable-coefficient
// 7-point systems like the PISO corrector's, on grids whose largest extent lies on each axis
// (the direct solver orders the largest extent slowest).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <omp.h>

#include "rodbed/cfd/banded_cholesky.hpp"
#include "rodbed/cfd/pressure_solver.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

// Gaussian elimination with partial pivoting of a dense copy: an independent reference.
std::vector<double> dense_solve(std::vector<std::vector<double>> a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (std::size_t c = col; c < n; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  std::vector<double> x(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = b[i];
    for (std::size_t c = i + 1; c < n; ++c) s -= a[i][c] * x[c];
    x[i] = s / a[i][i];
  }
  return x;
}

TEST(BandedCholesky, SolvesARandomBandedSystemAsDenseEliminationDoes) {
  const std::size_t n = 60, band = 7;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> a(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = (i >= band ? i - band : 0); j < i; ++j) a[i][j] = a[j][i] = u(rng);
  // Diagonal dominance makes it positive definite.
  for (std::size_t i = 0; i < n; ++i) {
    double row = 0;
    for (std::size_t j = 0; j < n; ++j) row += j == i ? 0 : std::abs(a[i][j]);
    a[i][i] = row + 0.5 + 0.5 * u(rng);
  }
  BandedCholesky chol;
  chol.reset(n, band);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = (i >= band ? i - band : 0); j <= i; ++j) chol.lower(i, j) = a[i][j];
  ASSERT_TRUE(chol.factor());
  std::vector<double> b(n);
  for (auto& v : b) v = u(rng);
  std::vector<double> x = b;
  chol.solve(x);
  const std::vector<double> reference = dense_solve(a, b);
  // Both solve a system of condition number below 10 (dominance margin 0.5 of entries <= 1
  // times 2 band): their difference is round-off, a few 1e-15 relative.
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(x[i], reference[i], 1e-12) << i;
}

TEST(BandedCholesky, RefusesAMatrixThatIsNotPositiveDefinite) {
  BandedCholesky chol;
  chol.reset(3, 1);
  // [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has eigenvalues 3, -1, 1.
  chol.lower(0, 0) = 1;
  chol.lower(1, 0) = 2;
  chol.lower(1, 1) = 1;
  chol.lower(2, 2) = 1;
  EXPECT_FALSE(chol.factor());
}

// A pressure system as the corrector builds it: positive face coefficients that vary over
// four orders of magnitude (void fraction squared over a_P), zero at walls, and a Dirichlet
// outlet (twice the face coefficient on the diagonal) on the top plane only.
PressureSolver::System random_pressure_system(std::array<int, 3> cells, unsigned seed) {
  const auto nx = static_cast<std::size_t>(cells[0]), ny = static_cast<std::size_t>(cells[1]),
             nz = static_cast<std::size_t>(cells[2]);
  const std::size_t n = nx * ny * nz;
  const std::array<std::size_t, 3> extent{nx, ny, nz};
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_coef(-2.0, 2.0), u(-1.0, 1.0);
  PressureSolver::System s;
  s.diag.assign(n, 0.0);
  for (auto& o : s.off) o.assign(n, 0.0);
  s.rhs.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const std::array<std::size_t, 3> ijk{c % nx, (c / nx) % ny, c / (nx * ny)};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (ijk[axis] + 1 < extent[axis]) {  // the face to the + neighbour, shared by both
        const double coef = std::pow(10.0, log_coef(rng));
        s.off[2 * axis + 1][c] = coef;
        s.off[2 * axis][c + stride[axis]] = coef;
        s.diag[c] += coef;
        s.diag[c + stride[axis]] += coef;
      } else if (axis == 2) {  // outlet face
        s.diag[c] += 2.0 * std::pow(10.0, log_coef(rng));
      }
    }
    s.rhs[c] = u(rng);
  }
  return s;
}

double relative_residual(const PressureSolver::System& s, std::array<int, 3> cells,
                         const std::vector<double>& x) {
  const auto nx = static_cast<std::size_t>(cells[0]), ny = static_cast<std::size_t>(cells[1]);
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  double r2 = 0, b2 = 0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    double ax = s.diag[c] * x[c];
    for (std::size_t dir = 0; dir < 6; ++dir)
      if (s.off[dir][c] != 0)
        ax -= s.off[dir][c] * x[dir % 2 == 0 ? c - stride[dir / 2] : c + stride[dir / 2]];
    r2 += (s.rhs[c] - ax) * (s.rhs[c] - ax);
    b2 += s.rhs[c] * s.rhs[c];
  }
  return std::sqrt(r2 / b2);
}

class PressureSolvers : public ::testing::TestWithParam<std::array<int, 3>> {};

TEST_P(PressureSolvers, DirectAndMultigridSolveTheSameSystem) {
  const std::array<int, 3> cells = GetParam();
  const double tolerance = 1e-10;
  PressureSolver direct(cells, tolerance, 500, PressureMethod::direct);
  PressureSolver hypre_multigrid(cells, tolerance, 500, PressureMethod::multigrid);
  PressureSolver threaded_multigrid(cells, tolerance, 500, PressureMethod::threaded_multigrid);
  ASSERT_TRUE(direct.direct());
  ASSERT_FALSE(hypre_multigrid.direct());
  for (unsigned seed = 1; seed <= 6; ++seed) {  // new coefficients every time, as every step
    // hypre's PFMG, then the threaded V-cycle (threaded_multigrid.hpp)
    PressureSolver& multigrid = seed <= 3 ? hypre_multigrid : threaded_multigrid;
    const PressureSolver::System s = random_pressure_system(cells, seed);
    direct.set_matrix(s);
    multigrid.set_matrix(s);
    std::vector<double> x_direct(s.rhs.size(), 1.0), x_multigrid(s.rhs.size(), 0.0);
    const PressureSolveResult rd = direct.solve(s.rhs, x_direct);
    const PressureSolveResult rm = multigrid.solve(s.rhs, x_multigrid);
    // The reported residuals are the true ones, and below the tolerance.
    EXPECT_NEAR(rd.relative_residual, relative_residual(s, cells, x_direct), 1e-14);
    EXPECT_LE(relative_residual(s, cells, x_direct), tolerance);
    EXPECT_LE(relative_residual(s, cells, x_multigrid), 2 * tolerance);
    EXPECT_GE(rm.iterations, 1);
    // Two solutions with residuals below tol differ by at most cond(A) tol relative; the
    // condition number of these systems is below 1e6, so they agree to 1e-4 at worst. The
    // direct solution is exact to round-off, so the real difference is the multigrid's error.
    double dx = 0, xs = 0;
    for (std::size_t c = 0; c < s.rhs.size(); ++c) {
      dx = std::max(dx, std::abs(x_direct[c] - x_multigrid[c]));
      xs = std::max(xs, std::abs(x_direct[c]));
    }
    EXPECT_LT(dx, 1e-4 * xs) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(LargestExtentOnEachAxis, PressureSolvers,
                         ::testing::Values(std::array<int, 3>{6, 3, 40},
                                           std::array<int, 3>{40, 3, 6},
                                           std::array<int, 3>{5, 30, 4},
                                           std::array<int, 3>{1, 1, 25},
                                           // four levels of the threaded V-cycle, odd extents
                                           std::array<int, 3>{24, 5, 41}));

// The threaded V-cycle's sums run in a fixed order: one, two and three threads (60 planes of
// the fine level, 30 of the next, run on one thread) give the same bits.
TEST(PressureSolver, ThreadedMultigridGivesTheSameBitsOnOneTwoAndThreeThreads) {
  const std::array<int, 3> cells{24, 6, 60};
  const PressureSolver::System s = random_pressure_system(cells, 9);
  std::vector<std::vector<double>> solutions;
  const int before = omp_get_max_threads();
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    PressureSolver solver(cells, 1e-10, 500, PressureMethod::threaded_multigrid);
    solver.set_matrix(s);
    std::vector<double> x(s.rhs.size(), 0.0);
    const PressureSolveResult r = solver.solve(s.rhs, x);
    EXPECT_GE(r.iterations, 1);
    solutions.push_back(x);
  }
  omp_set_num_threads(before);
  for (std::size_t t = 1; t < solutions.size(); ++t)
    for (std::size_t c = 0; c < solutions[0].size(); ++c)
      ASSERT_EQ(solutions[0][c], solutions[t][c]) << t + 1 << " threads, cell " << c;
}

// The matrix is symmetric, and the threaded V-cycle keeps the couplings to the lower neighbours
// only: a system whose upper couplings are cleared gives the same bits.
TEST(PressureSolver, ThreadedMultigridReadsOnlyTheLowerCouplings) {
  const std::array<int, 3> cells{24, 6, 60};
  const PressureSolver::System s = random_pressure_system(cells, 5);
  PressureSolver::System lower_only = s;
  for (const std::size_t dir : {1, 3, 5})
    std::fill(lower_only.off[dir].begin(), lower_only.off[dir].end(), 0.0);
  std::vector<std::vector<double>> solutions;
  for (const PressureSolver::System* system :
       std::array<const PressureSolver::System*, 2>{&s, &lower_only}) {
    PressureSolver solver(cells, 1e-10, 500, PressureMethod::threaded_multigrid);
    solver.set_matrix(*system);
    std::vector<double> x(s.rhs.size(), 0.0);
    EXPECT_GE(solver.solve(s.rhs, x).iterations, 1);
    solutions.push_back(x);
  }
  EXPECT_LE(relative_residual(s, cells, solutions[0]), 2e-10);
  for (std::size_t c = 0; c < solutions[0].size(); ++c)
    ASSERT_EQ(solutions[0][c], solutions[1][c]) << c;
}

TEST(PressureSolver, ThreadedMultigridStopsAtItsIterationLimitWithAnError) {
  const std::array<int, 3> cells{24, 6, 60};
  PressureSolver solver(cells, 1e-12, 2, PressureMethod::threaded_multigrid);
  const PressureSolver::System s = random_pressure_system(cells, 4);
  solver.set_matrix(s);
  std::vector<double> x(s.rhs.size(), 0.0);
  EXPECT_THROW(solver.solve(s.rhs, x), RunError);
}

TEST(PressureSolver, AutomaticChoiceIsDirectOnThePapersGridAndThreadedMultigridOnLargeOnes) {
  EXPECT_TRUE(PressureSolver({12, 3, 120}, 1e-10, 500).direct());
  EXPECT_TRUE(PressureSolver({24, 3, 240}, 1e-10, 500).direct());    // band 72
  EXPECT_FALSE(PressureSolver({24, 6, 240}, 1e-10, 500).direct());   // band 144
  EXPECT_TRUE(PressureSolver({24, 6, 240}, 1e-10, 500).threaded());  // in one process
  EXPECT_FALSE(PressureSolver({12, 3, 120}, 1e-10, 500).threaded());
  EXPECT_FALSE(PressureSolver({384, 3, 120}, 1e-10, 500).direct());  // band 360
  // The band is the product of the two smaller extents, whichever axes they lie on.
  EXPECT_EQ(PressureSolver::direct_band({12, 3, 120}), 36u);
  EXPECT_EQ(PressureSolver::direct_band({120, 3, 12}), 36u);
  EXPECT_EQ(PressureSolver::direct_band({3, 120, 12}), 36u);
}

TEST(PressureSolver, DirectSolverRefusesAMatrixThatIsNotPositiveDefinite) {
  const std::array<int, 3> cells{3, 1, 3};
  PressureSolver direct(cells, 1e-10, 500, PressureMethod::direct);
  PressureSolver::System s = random_pressure_system(cells, 7);
  s.off[1][0] = s.off[0][1] = 100 * s.diag[0];  // a coupling far stronger than the diagonals
  EXPECT_THROW(direct.set_matrix(s), RunError);
}

}  // namespace
}  // namespace rodbed
