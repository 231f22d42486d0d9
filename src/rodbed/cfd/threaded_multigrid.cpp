#include "rodbed/cfd/threaded_multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  for (Level& l : levels_) {
    const std::size_t n = l.cells();
    l.diag.assign(n, 0.0);
    for (auto& w : l.lower) w.assign(n + 1, 0.0);
    l.x.assign(n, 0.0);
    l.b.assign(n, 0.0);
    l.r.assign(n, 0.0);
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

// f(j, k, row) for every row of a level, its z-planes over threads.
template <class F>
void for_each_row(const std::array<int, 3>& n, bool threaded, F&& f) {
  const auto planes = static_cast<long long>(n[2]);
#pragma omp parallel for schedule(static) if (threaded)
  for (long long kk = 0; kk < planes; ++kk) {
    const int k = static_cast<int>(kk);
    for (int j = 0; j < n[1]; ++j) f(j, k, at(n, 0, j, k));
  }
}

}  // namespace

// One colour of Gauss-Seidel: cells with (i + j + k) % 2 == colour, each from its neighbours
// of the other colour only, so any order gives the same bits.
void ThreadedMultigrid::smooth(Level& l, int colour) const {
  for_each_row(l.n, l.cells() >= kThreadedCells, [&](int j, int k, std::size_t row) {
    double* x = l.x.data() + row;
    const Row r(x, l.lower, zero_row_.data(), l.n, j, k, row);
    const double* b = l.b.data() + row;
    const double* inv = l.inverse_diag.data() + row;
    for (int i = (j + k + colour) & 1; i < l.n[0]; i += 2)
      x[i] = (b[i] + r.neighbour_sum(i)) * inv[i];
  });
}

// The first red sweep from x = 0: red cells b / diag, black cells 0 (one pass, no fill).
void ThreadedMultigrid::smooth_from_zero(Level& l) const {
  for_each_row(l.n, l.cells() >= kThreadedCells, [&](int j, int k, std::size_t row) {
    double* x = l.x.data() + row;
    const double* b = l.b.data() + row;
    const double* inv = l.inverse_diag.data() + row;
    for (int i = 0; i < l.n[0]; ++i) x[i] = ((i + j + k) & 1) == 0 ? b[i] * inv[i] : 0.0;
  });
}

void ThreadedMultigrid::apply(const Level& l, const std::vector<double>& xv,
                              std::vector<double>& y) const {
  for_each_row(l.n, l.cells() >= kThreadedCells, [&](int j, int k, std::size_t row) {
    const Row r(xv.data() + row, l.lower, zero_row_.data(), l.n, j, k, row);
    const double* d = l.diag.data() + row;
    double* out = y.data() + row;
    for (int i = 0; i < l.n[0]; ++i) out[i] = d[i] * r.x[i] - r.neighbour_sum(i);
  });
}

void ThreadedMultigrid::residual(const Level& l, const std::vector<double>& x,
                                 const std::vector<double>& b, std::vector<double>& r) const {
  apply(l, x, r);
  const auto n = static_cast<long long>(l.cells());
#pragma omp parallel for schedule(static) if (l.cells() >= kThreadedCells)
  for (long long p = 0; p < n; ++p)
    r[static_cast<std::size_t>(p)] =
        b[static_cast<std::size_t>(p)] - r[static_cast<std::size_t>(p)];
}

// x of this level from b, starting from zero.
void ThreadedMultigrid::vcycle(std::size_t level) {
  Level& l = levels_[level];
  if (level + 1 == levels_.size()) {
    l.x = l.b;
    coarsest_.solve(l.x);
    return;
  }
  smooth_from_zero(l);
  smooth(l, 1);
  residual(l, l.x, l.b, l.r);
  Level& c = levels_[level + 1];
  // b_c = P^T r: the sum over each aggregate
  for_each_cell(c.n, c.cells() >= kThreadedCells, [&](int ic, int jc, int kc) {
    double s = 0;
    for (int k = kc * l.ratio[2]; k < std::min((kc + 1) * l.ratio[2], l.n[2]); ++k)
      for (int j = jc * l.ratio[1]; j < std::min((jc + 1) * l.ratio[1], l.n[1]); ++j)
        for (int i = ic * l.ratio[0]; i < std::min((ic + 1) * l.ratio[0], l.n[0]); ++i)
          s += l.r[at(l.n, i, j, k)];
    c.b[at(c.n, ic, jc, kc)] = s;
  });
  vcycle(level + 1);
  // x += P x_c
  for_each_cell(l.n, l.cells() >= kThreadedCells, [&](int i, int j, int k) {
    l.x[at(l.n, i, j, k)] +=
        kCorrectionWeight * c.x[at(c.n, i / l.ratio[0], j / l.ratio[1], k / l.ratio[2])];
  });
  smooth(l, 1);
  smooth(l, 0);
}

double ThreadedMultigrid::dot(const std::vector<double>& a, const std::vector<double>& b,
                              const Level& l) {
  const std::size_t per_plane = static_cast<std::size_t>(l.n[0]) * static_cast<std::size_t>(l.n[1]);
  plane_sums_.resize(static_cast<std::size_t>(l.n[2]));
  const auto planes = static_cast<long long>(l.n[2]);
#pragma omp parallel for schedule(static) if (l.cells() >= kThreadedCells)
  for (long long kk = 0; kk < planes; ++kk) {
    const std::size_t first = static_cast<std::size_t>(kk) * per_plane;
    double s = 0;
    for (std::size_t p = first; p < first + per_plane; ++p) s += a[p] * b[p];
    plane_sums_[static_cast<std::size_t>(kk)] = s;
  }
  double sum = 0;
  for (const double s : plane_sums_) sum += s;
  return sum;
}

MultigridResult ThreadedMultigrid::solve(const std::vector<double>& b, std::vector<double>& x,
                                         double tolerance, int max_iterations) {
  Level& fine = levels_.front();
  const std::size_t n = fine.cells();
  r_.resize(n);
  z_.resize(n);
  p_.resize(n);
  q_.resize(n);
  MultigridResult result;
  const double b_norm = std::sqrt(dot(b, b, fine));
  if (b_norm == 0) {
    std::fill(x.begin(), x.end(), 0.0);
    return result;
  }
  residual(fine, x, b, r_);
  double r_norm = std::sqrt(dot(r_, r_, fine));
  result.relative_residual = r_norm / b_norm;
  if (result.relative_residual <= tolerance) return result;
  // z = M^-1 r: the V-cycle on the fine level's b
  // z = M^-1 r: the V-cycle with r as the fine level's b and z as its x (swapped in, not
  // copied)
  auto precondition = [&]() {
    std::swap(fine.b, r_);
    std::swap(fine.x, z_);
    vcycle(0);
    std::swap(fine.b, r_);
    std::swap(fine.x, z_);
  };
  precondition();
  p_ = z_;
  double rz = dot(r_, z_, fine);
  const auto cells = static_cast<long long>(n);
  while (result.iterations < max_iterations) {
    apply(fine, p_, q_);
    const double alpha = rz / dot(p_, q_, fine);
#pragma omp parallel for schedule(static) if (n >= kThreadedCells)
    for (long long cc = 0; cc < cells; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      x[c] += alpha * p_[c];
      r_[c] -= alpha * q_[c];
    }
    ++result.iterations;
    r_norm = std::sqrt(dot(r_, r_, fine));
    result.relative_residual = r_norm / b_norm;
    if (result.relative_residual <= tolerance) break;
    precondition();
    const double rz_new = dot(r_, z_, fine);
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (n >= kThreadedCells)
    for (long long cc = 0; cc < cells; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      p_[c] = z_[c] + beta * p_[c];
    }
  }
  return result;
}

}  // namespace rodbed
