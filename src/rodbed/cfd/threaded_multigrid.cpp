#include "rodbed/cfd/threaded_multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

// Levels stop coarsening at this many cells; the coarsest is factored.
constexpr std::size_t kCoarsestCells = 512;
// Loops over fewer cells run on one thread (the fork costs more).
constexpr std::size_t kThreadedCells = 4096;
// The coarse correction over-weighted: piecewise-constant interpolation leaves the coarse
// correction too smooth and too small. 1.4 took the PCG from 33 to 25 iterations on a 24 x 6 x
// 240 test system (1.0 and 1.7: 33 and 27); a constant weight keeps the V-cycle symmetric.
constexpr double kCorrectionWeight = 1.4;

std::size_t at(const std::array<int, 3>& n, int i, int j, int k) {
  return static_cast<std::size_t>(i) +
         static_cast<std::size_t>(n[0]) *
             (static_cast<std::size_t>(j) +
              static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
}

// f(i, j, k) for every cell of an n grid, its z-planes over threads.
template <class F>
void for_each_cell(const std::array<int, 3>& n, bool threaded, F&& f) {
  const auto planes = static_cast<long long>(n[2]);
#pragma omp parallel for schedule(static) if (threaded)
  for (long long kk = 0; kk < planes; ++kk) {
    const int k = static_cast<int>(kk);
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) f(i, j, k);
  }
}

}  // namespace

ThreadedMultigrid::ThreadedMultigrid(std::array<int, 3> cells) {
  Level fine;
  fine.n = cells;
  levels_.push_back(std::move(fine));
  while (levels_.back().cells() > kCoarsestCells) {
    Level& l = levels_.back();
    Level next;
    bool coarser = false;
    for (std::size_t d = 0; d < 3; ++d) {
      l.ratio[d] = l.n[d] > 1 ? 2 : 1;
      next.n[d] = (l.n[d] + l.ratio[d] - 1) / l.ratio[d];
      coarser = coarser || l.ratio[d] > 1;
    }
    if (!coarser) break;
    levels_.push_back(std::move(next));
  }
  for (std::size_t level = 0; level < levels_.size(); ++level) {
    Level& l = levels_[level];
    const std::size_t n = l.cells();
    l.shared = n >= kThreadedCells;
    l.diag.assign(n, 0.0);
    for (auto& w : l.lower) w.assign(n + 1, 0.0);
    // The fine level's x and b are the PCG's z and r; the coarsest level has no residual.
    if (level > 0 || levels_.size() == 1) {
      l.x.assign(n, 0.0);
      l.b.assign(n, 0.0);
    }
    if (level + 1 < levels_.size()) l.r.assign(n, 0.0);
  }
  zero_row_.assign(static_cast<std::size_t>(cells[0]), 0.0);
}

void ThreadedMultigrid::set_matrix(const std::vector<double>& diag,
                                   const std::array<std::vector<double>, 6>& off) {
  Level& fine = levels_.front();
  if (diag.size() != fine.cells()) throw std::logic_error("ThreadedMultigrid: matrix size");
  for_each_cell(fine.n, fine.cells() >= kThreadedCells, [&](int i, int j, int k) {
    const std::size_t q = at(fine.n, i, j, k);
    fine.diag[q] = diag[q];
    const std::array<int, 3> ijk{i, j, k};
    for (std::size_t d = 0; d < 3; ++d) fine.lower[d][q] = ijk[d] > 0 ? off[2 * d][q] : 0.0;
  });
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) coarsen(l);
  for (Level& l : levels_) {
    l.inverse_diag.resize(l.cells());
    const auto cells = static_cast<long long>(l.cells());
#pragma omp parallel for schedule(static) if (l.cells() >= kThreadedCells)
    for (long long q = 0; q < cells; ++q)
      l.inverse_diag[static_cast<std::size_t>(q)] = 1.0 / l.diag[static_cast<std::size_t>(q)];
  }
  // The coarsest level, factored (z slowest, band nx ny).
  const Level& c = levels_.back();
  const std::size_t n = c.cells();
  const auto nx = static_cast<std::size_t>(c.n[0]), nxy = nx * static_cast<std::size_t>(c.n[1]);
  coarsest_.reset(n, std::min(nxy, n - 1));
  const std::array<std::size_t, 3> stride{1, nx, nxy};
  for (std::size_t q = 0; q < n; ++q) {
    coarsest_.lower(q, q) = c.diag[q];
    for (std::size_t axis = 0; axis < 3; ++axis)
      if (c.lower[axis][q] != 0) coarsest_.lower(q, q - stride[axis]) = -c.lower[axis][q];
  }
  if (!coarsest_.factor())
    throw RunError(
        "gas pressure equation: the matrix is not positive definite (the threaded multigrid's "
        "coarsest factor has a non-positive pivot); the gas state is not physical");
}

// A_c = P^T A P for aggregates of ratio cells along each axis: the coarse coupling across a
// face is the sum of the fine couplings across it, and those inside an aggregate leave its
// diagonal (subtracted in the order of the fine cells and of -d before +d, the order of a
// six-coupling form, so that the bits are those of summing both sides).
void ThreadedMultigrid::coarsen(std::size_t level) {
  const Level& f = levels_[level];
  Level& c = levels_[level + 1];
  const std::array<std::size_t, 3> stride{
      1, static_cast<std::size_t>(f.n[0]),
      static_cast<std::size_t>(f.n[0]) * static_cast<std::size_t>(f.n[1])};
  for_each_cell(c.n, c.cells() >= kThreadedCells, [&](int ic, int jc, int kc) {
    const std::size_t q = at(c.n, ic, jc, kc);
    const std::array<int, 3> lo{ic * f.ratio[0], jc * f.ratio[1], kc * f.ratio[2]};
    const std::array<int, 3> hi{std::min(lo[0] + f.ratio[0], f.n[0]),
                                std::min(lo[1] + f.ratio[1], f.n[1]),
                                std::min(lo[2] + f.ratio[2], f.n[2])};
    double diag = 0;
    std::array<double, 3> lower{};
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j)
        for (int i = lo[0]; i < hi[0]; ++i) {
          const std::size_t p = at(f.n, i, j, k);
          diag += f.diag[p];
          const std::array<int, 3> ijk{i, j, k};
          for (std::size_t d = 0; d < 3; ++d) {
            // -d neighbour: inside the aggregate when not at its low edge
            if (ijk[d] > lo[d])
              diag -= f.lower[d][p];
            else
              lower[d] += f.lower[d][p];
            // +d neighbour: inside when not at the high edge (whose coupling is the coarse
            // +d neighbour's lower one)
            if (ijk[d] + 1 < hi[d]) diag -= f.lower[d][p + stride[d]];
          }
        }
    c.diag[q] = diag;
    for (std::size_t d = 0; d < 3; ++d) c.lower[d][q] = lower[d];
  });
}

namespace {

// Row (j, k) of a level: the values of its cells and of the rows next to it along y and z
// (the row itself where there is none: its coupling is zero there, so any finite value
// serves), and the couplings: -x, -y, -z of the row's cells, +y and +z those of the row beyond
// (ZERO_ROW at the high end), +x the -x of the next cell (the entry past a row's last cell is
// the -x of the next row's first, or the padding: 0).
struct Row {
  const double* x;
  const double *south, *north, *below, *above;
  const double *west_of, *south_of, *north_of, *below_of, *above_of;
  int nx;
  Row(const double* x_row, const std::array<std::vector<double>, 3>& lower, const double* zero_row,
      const std::array<int, 3>& n, int j, int k, std::size_t row)
      : x(x_row), nx(n[0]) {
    const std::size_t sy = static_cast<std::size_t>(n[0]), sz = sy * static_cast<std::size_t>(n[1]);
    south = j > 0 ? x - sy : x;
    north = j + 1 < n[1] ? x + sy : x;
    below = k > 0 ? x - sz : x;
    above = k + 1 < n[2] ? x + sz : x;
    west_of = lower[0].data() + row;
    south_of = lower[1].data() + row;
    north_of = j + 1 < n[1] ? south_of + sy : zero_row;
    below_of = lower[2].data() + row;
    above_of = k + 1 < n[2] ? below_of + sz : zero_row;
  }
  // sum over the neighbours of cell i of coupling * x
  [[nodiscard]] double neighbour_sum(int i) const {
    const double west = i > 0 ? x[i - 1] : 0.0, east = i + 1 < nx ? x[i + 1] : 0.0;
    return west_of[i] * west + west_of[i + 1] * east + south_of[i] * south[i] +
           north_of[i] * north[i] + below_of[i] * below[i] + above_of[i] * above[i];
  }
};

// f(k) for every z-plane k of a level. Shared: the planes go over the threads of the team the
// solve runs in (an orphaned `omp for`, its barrier at the end); otherwise all run on the
// calling thread.
template <class F>
void for_each_plane(int planes, bool shared, F&& f) {
  if (shared) {
#pragma omp for schedule(static)
    for (int k = 0; k < planes; ++k) f(k);
  } else {
    for (int k = 0; k < planes; ++k) f(k);
  }
}

// The sum of a dot product's plane sums, in plane order: the same bits on every thread and at
// every thread count.
double sum_in_order(const std::vector<double>& plane_sums) {
  double sum = 0;
  for (const double s : plane_sums) sum += s;
  return sum;
}

}  // namespace

std::size_t ThreadedMultigrid::plane_cells(const Level& l) {
  return static_cast<std::size_t>(l.n[0]) * static_cast<std::size_t>(l.n[1]);
}

// One colour of Gauss-Seidel: cells with (i + j + k) % 2 == colour, each from its neighbours
// of the other colour only, so any order gives the same bits.
void ThreadedMultigrid::smooth(const Level& l, double* x, const double* b, int colour) const {
  for_each_plane(l.n[2], l.shared, [&](int k) {
    for (int j = 0; j < l.n[1]; ++j) {
      const std::size_t row = at(l.n, 0, j, k);
      const Row r(x + row, l.lower, zero_row_.data(), l.n, j, k, row);
      double* xr = x + row;
      const double* br = b + row;
      const double* inv = l.inverse_diag.data() + row;
      for (int i = (j + k + colour) & 1; i < l.n[0]; i += 2)
        xr[i] = (br[i] + r.neighbour_sum(i)) * inv[i];
    }
  });
}

// The first red sweep from x = 0: red cells b / diag, black cells 0 (one pass, no fill).
void ThreadedMultigrid::smooth_from_zero(const Level& l, double* x, const double* b) const {
  for_each_plane(l.n[2], l.shared, [&](int k) {
    for (int j = 0; j < l.n[1]; ++j) {
      const std::size_t row = at(l.n, 0, j, k);
      const double* inv = l.inverse_diag.data() + row;
      for (int i = 0; i < l.n[0]; ++i)
        x[row + i] = ((i + j + k) & 1) == 0 ? b[row + i] * inv[i] : 0.0;
    }
  });
}

// r = b - A x on plane k.
void ThreadedMultigrid::residual_plane(const Level& l, const double* x, const double* b, double* r,
                                       int k) const {
  for (int j = 0; j < l.n[1]; ++j) {
    const std::size_t row = at(l.n, 0, j, k);
    const Row rw(x + row, l.lower, zero_row_.data(), l.n, j, k, row);
    const double* d = l.diag.data() + row;
    for (int i = 0; i < l.n[0]; ++i) {
      const double ax = d[i] * rw.x[i] - rw.neighbour_sum(i);
      r[row + i] = b[row + i] - ax;
    }
  }
}

// The residual of level LEVEL and b_c = P^T r on the next, by coarse plane (each takes the
// residual of its own fine planes, then sums its aggregates in the order of their cells).
void ThreadedMultigrid::restrict_residual(std::size_t level, const double* x, const double* b) {
  Level& l = levels_[level];
  Level& c = levels_[level + 1];
  for_each_plane(c.n[2], l.shared, [&](int kc) {
    const int k_end = std::min((kc + 1) * l.ratio[2], l.n[2]);
    for (int k = kc * l.ratio[2]; k < k_end; ++k) residual_plane(l, x, b, l.r.data(), k);
    for (int jc = 0; jc < c.n[1]; ++jc)
      for (int ic = 0; ic < c.n[0]; ++ic) {
        double s = 0;
        for (int k = kc * l.ratio[2]; k < k_end; ++k)
          for (int j = jc * l.ratio[1]; j < std::min((jc + 1) * l.ratio[1], l.n[1]); ++j)
            for (int i = ic * l.ratio[0]; i < std::min((ic + 1) * l.ratio[0], l.n[0]); ++i)
              s += l.r[at(l.n, i, j, k)];
        c.b[at(c.n, ic, jc, kc)] = s;
      }
  });
}

// x of level LEVEL from b, starting from zero. Levels too small to share run on one thread;
// the others wait at the end of its `single`.
void ThreadedMultigrid::vcycle(std::size_t level, double* x, const double* b) {
  Level& l = levels_[level];
  if (level + 1 == levels_.size()) {
    std::copy(b, b + l.cells(), l.x.begin());
    coarsest_.solve(l.x);
    if (x != l.x.data()) std::copy(l.x.begin(), l.x.end(), x);
    return;
  }
  smooth_from_zero(l, x, b);
  smooth(l, x, b, 1);
  restrict_residual(level, x, b);
  Level& c = levels_[level + 1];
  if (l.shared && !c.shared) {
#pragma omp single
    vcycle(level + 1, c.x.data(), c.b.data());
  } else {
    vcycle(level + 1, c.x.data(), c.b.data());
  }
  // x += P x_c
  for_each_plane(l.n[2], l.shared, [&](int k) {
    for (int j = 0; j < l.n[1]; ++j)
      for (int i = 0; i < l.n[0]; ++i)
        x[at(l.n, i, j, k)] +=
            kCorrectionWeight * c.x[at(c.n, i / l.ratio[0], j / l.ratio[1], k / l.ratio[2])];
  });
  smooth(l, x, b, 1);
  smooth(l, x, b, 0);
}

double ThreadedMultigrid::dot(const double* a, const double* b, std::vector<double>& plane_sums) {
  const Level& fine = levels_.front();
  const std::size_t per_plane = plane_cells(fine);
  for_each_plane(fine.n[2], fine.shared, [&](int k) {
    const std::size_t first = static_cast<std::size_t>(k) * per_plane;
    double s = 0;
    for (std::size_t p = first; p < first + per_plane; ++p) s += a[p] * b[p];
    plane_sums[static_cast<std::size_t>(k)] = s;
  });
  return sum_in_order(plane_sums);
}

MultigridResult ThreadedMultigrid::solve(const std::vector<double>& b, std::vector<double>& x,
                                         double tolerance, int max_iterations) {
  const Level& fine = levels_.front();
  const std::size_t n = fine.cells();
  if (b.size() != n || x.size() != n) throw std::logic_error("ThreadedMultigrid: vector size");
  r_.resize(n);
  z_.resize(n);
  p_.resize(n);
  q_.resize(n);
  for (auto& sums : plane_sums_) sums.resize(static_cast<std::size_t>(fine.n[2]));
  MultigridResult result;
  // One parallel region for the whole solve: its phases are separated by the barriers of their
  // loops, not by a fork and join each (about 1.5 us more each on two threads, and a solve on
  // the 24 x 6 x 240 grid has about 25 phases per iteration: BENCHMARKS.md).
#pragma omp parallel if (fine.shared)
  {
    const MultigridResult mine = pcg(b.data(), x.data(), tolerance, max_iterations);
    if (omp_get_thread_num() == 0) result = mine;
  }
  return result;
}

// The PCG iteration, run by every thread of the team: each computes the same scalars from the
// same plane sums, so all take the same branches.
MultigridResult ThreadedMultigrid::pcg(const double* b, double* x, double tolerance,
                                       int max_iterations) {
  const Level& fine = levels_.front();
  const int planes = fine.n[2];
  const std::size_t per_plane = plane_cells(fine);
  MultigridResult result;
  std::vector<double>& bb_sums = plane_sums_[0];
  std::vector<double>& rr_sums = plane_sums_[1];
  std::vector<double>& pq_sums = plane_sums_[2];
  std::vector<double>& rz_sums = plane_sums_[3];
  const double b_norm = std::sqrt(dot(b, b, bb_sums));
  if (b_norm == 0) {
    for_each_plane(planes, fine.shared, [&](int k) {
      std::fill_n(x + static_cast<std::size_t>(k) * per_plane, per_plane, 0.0);
    });
    return result;
  }
  // r = b - A x, and r . r plane by plane while the plane is in cache
  for_each_plane(planes, fine.shared, [&](int k) {
    residual_plane(fine, x, b, r_.data(), k);
    const std::size_t first = static_cast<std::size_t>(k) * per_plane;
    double s = 0;
    for (std::size_t c = first; c < first + per_plane; ++c) s += r_[c] * r_[c];
    rr_sums[static_cast<std::size_t>(k)] = s;
  });
  double r_norm = std::sqrt(sum_in_order(rr_sums));
  result.relative_residual = r_norm / b_norm;
  if (result.relative_residual <= tolerance) return result;
  // z = M^-1 r: the V-cycle with r as the fine level's b and z as its x
  vcycle(0, z_.data(), r_.data());
  for_each_plane(planes, fine.shared, [&](int k) {
    const std::size_t first = static_cast<std::size_t>(k) * per_plane;
    std::copy_n(z_.data() + first, per_plane, p_.data() + first);
  });
  double rz = dot(r_.data(), z_.data(), rz_sums);
  while (result.iterations < max_iterations) {
    // q = A p, and p . q plane by plane
    for_each_plane(planes, fine.shared, [&](int k) {
      double s = 0;
      for (int j = 0; j < fine.n[1]; ++j) {
        const std::size_t row = at(fine.n, 0, j, k);
        const Row rw(p_.data() + row, fine.lower, zero_row_.data(), fine.n, j, k, row);
        const double* d = fine.diag.data() + row;
        for (int i = 0; i < fine.n[0]; ++i) {
          q_[row + i] = d[i] * rw.x[i] - rw.neighbour_sum(i);
          s += p_[row + i] * q_[row + i];
        }
      }
      pq_sums[static_cast<std::size_t>(k)] = s;
    });
    const double alpha = rz / sum_in_order(pq_sums);
    // x += alpha p, r -= alpha q, and r . r plane by plane
    for_each_plane(planes, fine.shared, [&](int k) {
      const std::size_t first = static_cast<std::size_t>(k) * per_plane;
      double s = 0;
      for (std::size_t c = first; c < first + per_plane; ++c) {
        x[c] += alpha * p_[c];
        r_[c] -= alpha * q_[c];
        s += r_[c] * r_[c];
      }
      rr_sums[static_cast<std::size_t>(k)] = s;
    });
    ++result.iterations;
    r_norm = std::sqrt(sum_in_order(rr_sums));
    result.relative_residual = r_norm / b_norm;
    if (result.relative_residual <= tolerance) break;
    vcycle(0, z_.data(), r_.data());
    const double rz_new = dot(r_.data(), z_.data(), rz_sums);
    const double beta = rz_new / rz;
    rz = rz_new;
    for_each_plane(planes, fine.shared, [&](int k) {
      const std::size_t first = static_cast<std::size_t>(k) * per_plane;
      for (std::size_t c = first; c < first + per_plane; ++c) p_[c] = z_[c] + beta * p_[c];
    });
  }
  return result;
}

}  // namespace rodbed
