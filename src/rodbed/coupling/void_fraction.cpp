#include "rodbed/coupling/void_fraction.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>

#include <omp.h>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "rodbed/core/parallel_chunks.hpp"

namespace rodbed {

VoidFraction::VoidFraction(const std::vector<RodShape>& shapes, Halo halo, const GasHalo* cut)
    : halo_(std::move(halo)), cut_(cut) {
  patterns_.reserve(shapes.size());
  for (const RodShape& s : shapes) {
    patterns_.push_back(SatellitePattern::of_rod(s.radius, s.shaft_length));
    SatelliteVectors b;
    for (std::size_t k = 0; k < kSatellites; ++k) {
      const Vec3& p = patterns_.back().body[k];
      b.x[k] = p.x(), b.y[k] = p.y(), b.z[k] = p.z();
    }
    body_points_.push_back(b);
  }
}

namespace {

// Grid::nearest_cell for the 16 satellites of a rod at once, in 32-bit integers, four at a time
// with AVX2 (the compiler keeps such loops scalar; a call per satellite was most of the
// deposit's time). The same cells: clamp into the box, scale by 1 / spacing, truncate, clamp to
// the last cell and to the stored block.
struct CellLocator {
  std::array<double, 3> inverse_spacing{}, length{};
  std::array<std::int32_t, 3> last{}, lo{}, hi{};  // n - 1; the stored block [lo, hi - 1]
  std::int32_t sx = 1, sy = 1;                     // the stored block's extents in x and y

  explicit CellLocator(const Grid& g) {
    const Vec3 inv = g.inverse_spacing();
    for (std::size_t d = 0; d < 3; ++d) {
      const auto e = static_cast<Eigen::Index>(d);
      inverse_spacing[d] = inv[e];
      length[d] = g.length[e];
      last[d] = g.n[d] - 1;
      lo[d] = g.stored.lo[d];
      hi[d] = g.stored.hi[d] - 1;
    }
    sx = g.stored.hi[0] - g.stored.lo[0];
    sy = g.stored.hi[1] - g.stored.lo[1];
  }

  // The stored index along axis d of the cells of the points at X (16 of them).
  void axis_cells(std::size_t d, const double* x, std::int32_t* out) const {
#if defined(__AVX2__)
    const __m256d len = _mm256_set1_pd(length[d]), inv = _mm256_set1_pd(inverse_spacing[d]);
    const __m128i top = _mm_set1_epi32(last[d]), l = _mm_set1_epi32(lo[d]),
                  h = _mm_set1_epi32(hi[d]);
    for (std::size_t k = 0; k < kSatellites; k += 4) {
      // max(x, 0) gives 0 for a NaN, as the scalar branch below does
      const __m256d inside =
          _mm256_min_pd(_mm256_max_pd(_mm256_load_pd(x + k), _mm256_setzero_pd()), len);
      __m128i v = _mm256_cvttpd_epi32(_mm256_mul_pd(inside, inv));
      v = _mm_min_epi32(_mm_max_epi32(_mm_min_epi32(v, top), l), h);
      _mm_store_si128(reinterpret_cast<__m128i*>(out + k), _mm_sub_epi32(v, l));
    }
#else
    for (std::size_t k = 0; k < kSatellites; ++k) {
      const double above = x[k] > 0.0 ? x[k] : 0.0;
      const double inside = above < length[d] ? above : length[d];
      const auto v = static_cast<std::int32_t>(inside * inverse_spacing[d]);
      out[k] = std::clamp(std::min(v, last[d]), lo[d], hi[d]) - lo[d];
    }
#endif
  }
};

// Bit k set where cells[k] != cells[k - 1], and bit 0: where the runs of equal cells start.
std::uint32_t cell_changes(const std::uint32_t* cells) {
  static_assert(kSatellites == 16);
#if defined(__AVX2__)
  const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cells));
  const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cells + 8));
  const __m256i a_before =
      _mm256_permutevar8x32_epi32(a, _mm256_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6));
  const __m256i b_before = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cells + 7));
  const auto same = [](__m256i x, __m256i y) {
    return static_cast<std::uint32_t>(
        _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(x, y))));
  };
  return (~(same(a, a_before) | (same(b, b_before) << 8)) & 0xFFFFU) | 1U;
#else
  std::uint32_t starts = 1;
  for (std::size_t k = 1; k < kSatellites; ++k)
    starts |= static_cast<std::uint32_t>(cells[k] != cells[k - 1]) << k;
  return starts;
#endif
}

}  // namespace

VoidFraction::SatelliteVectors VoidFraction::levers(const ParticleStore& ps, std::size_t i) const {
  const SatelliteVectors& b = body_points_[static_cast<std::size_t>(ps.shape[i])];
  const Mat3 rot = ps.orientation[i].toRotationMatrix();
  SatelliteVectors r;
  for (std::size_t k = 0; k < kSatellites; ++k) {
    r.x[k] = rot(0, 0) * b.x[k] + rot(0, 1) * b.y[k] + rot(0, 2) * b.z[k];
    r.y[k] = rot(1, 0) * b.x[k] + rot(1, 1) * b.y[k] + rot(1, 2) * b.z[k];
    r.z[k] = rot(2, 0) * b.x[k] + rot(2, 1) * b.y[k] + rot(2, 2) * b.z[k];
  }
  return r;
}

void VoidFraction::deposit(const ParticleStore& ps, GasFields& fields) {
  const Grid& g = fields.grid;
  owned_ = g.owned;
  stored_ = g.stored;
  const std::size_t n = ps.n_owned;
  const std::size_t cells = g.cells();
  cell_.resize(n * kSatellites);
  run_starts_.resize(n);
  solids_.resize(cells);
  momentum_.resize(cells);
  const CellLocator locator(g);
  // Each thread deposits a contiguous range of rods into its own cell sums; the sums are then
  // added in thread order (deterministic; one thread adds in rod order, as a serial loop does).
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (partial_.size() < threads) partial_.resize(threads);
  // One process holding the whole grid: the cells' sums are complete inside the region, and
  // their voidage follows there (a region less); otherwise after the processes' sums.
  const bool alone = cut_ == nullptr && halo_.communicator().size() == 1;
  int team = 1;
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    CellSums& mine = partial_[static_cast<std::size_t>(t)];
    clear_cell_sums(mine.solids, cells, mine.span, 0.0);
    clear_cell_sums(mine.momentum, cells, mine.span, Vec3(Vec3::Zero()));
    // in a local, stored once: the threads' partial structs share cache lines
    CellSpan span;
    double rods_volume = 0;
    const auto [first, last] = chunk_range(n, nt, t);
    for (std::size_t i = first; i < last; ++i) {
      const double volume = ps.shapes[static_cast<std::size_t>(ps.shape[i])].volume;
      rods_volume += volume;
      const double share = volume / kSatellites;
      const SatelliteVectors r = levers(ps, i);
      const Vec3& x = ps.position[i];
      alignas(32) std::array<double, kSatellites> px, py, pz;
      for (std::size_t k = 0; k < kSatellites; ++k) {
        px[k] = x.x() + r.x[k];
        py[k] = x.y() + r.y[k];
        pz[k] = x.z() + r.z[k];
      }
      alignas(32) std::array<std::int32_t, kSatellites> ci, cj, ck;
      locator.axis_cells(0, px.data(), ci.data());
      locator.axis_cells(1, py.data(), cj.data());
      locator.axis_cells(2, pz.data(), ck.data());
      // the satellite moves with the rigid rod: v + omega x r (docs/model.md section 6)
      const Vec3& v = ps.velocity[i];
      const Vec3& w = ps.omega[i];
      alignas(32) std::array<double, kSatellites> mx, my, mz;
      for (std::size_t k = 0; k < kSatellites; ++k) {
        mx[k] = share * (v.x() + (w.y() * r.z[k] - w.z() * r.y[k]));
        my[k] = share * (v.y() + (w.z() * r.x[k] - w.x() * r.z[k]));
        mz[k] = share * (v.z() + (w.x() * r.y[k] - w.y() * r.x[k]));
      }
      std::uint32_t* rod_cells = &cell_[slot(i, 0)];
      for (std::size_t k = 0; k < kSatellites; ++k)
        rod_cells[k] =
            static_cast<std::uint32_t>(ci[k] + locator.sx * (cj[k] + locator.sy * ck[k]));
      run_starts_[i] = static_cast<std::uint16_t>(cell_changes(rod_cells));
      for (std::size_t k = 0; k < kSatellites; ++k) {
        const std::uint32_t c = rod_cells[k];
        span.cover(c);
        mine.solids[c] += share;
        mine.momentum[c] += Vec3(mx[k], my[k], mz[k]);
      }
    }
    mine.span = span;
    mine.rods_volume = rods_volume;
#pragma omp master
    team = nt;
#pragma omp barrier
    const CellSumShare share = cell_sum_share(cells, covered_by(partial_, nt), nt, t);
    add_thread_sums(
        solids_, share, partial_, nt,
        [](const CellSums& s) -> const std::vector<double>& { return s.solids; }, 0.0);
    add_thread_sums(
        momentum_, share, partial_, nt,
        [](const CellSums& s) -> const std::vector<Vec3>& { return s.momentum; },
        Vec3(Vec3::Zero()));
    if (alone) {
#pragma omp barrier
      voidage_from_sums(fields, nt, t);
    }
  }
  if (!alone) {
    // Satellites in another process's cells: their volume and momentum to the owners.
    sum_cells(solids_);
    sum_cells(momentum_);
#pragma omp parallel
    {
#pragma omp master
      team = omp_get_num_threads();
      voidage_from_sums(fields, omp_get_num_threads(), omp_get_thread_num());
    }
  }
  // the diagnostics, thread by thread in order (deterministic)
  rods_volume_ = 0;
  double solids = 0;
  min_voidage_ = 1;
  for (std::size_t q = 0; q < static_cast<std::size_t>(team); ++q) {
    rods_volume_ += partial_[q].rods_volume;
    solids += partial_[q].cells_solids;
    min_voidage_ = std::min(min_voidage_, partial_[q].min_voidage);
  }
  solids_volume_ = cut_ == nullptr ? halo_.sum_over_cells(solids) : sum_over_owned(solids_);
}

void VoidFraction::voidage_from_sums(GasFields& fields, int threads, int thread) {
  const double vc = fields.grid.cell_volume();
  const auto [c0, c1] = chunk_range(solids_.size(), threads, thread);
  double cells_solids = 0, min_voidage = 1;
  for (std::size_t c = c0; c < c1; ++c) {
    const double solids = solids_[c];
    cells_solids += solids;
    fields.voidage[c] = 1.0 - solids / vc;
    min_voidage = std::min(min_voidage, fields.voidage[c]);
    fields.solids_velocity[c] = solids > 0 ? Vec3(momentum_[c] / solids) : Vec3::Zero();
  }
  CellSums& mine = partial_[static_cast<std::size_t>(thread)];
  mine.cells_solids = cells_solids;
  mine.min_voidage = min_voidage;
}

Vec3 VoidFraction::satellite_position(const ParticleStore& ps, std::size_t i, int k) const {
  const SatelliteVectors r = levers(ps, i);
  const auto s = static_cast<std::size_t>(k);
  const Vec3& x = ps.position[i];
  return {x.x() + r.x[s], x.y() + r.y[s], x.z() + r.z[s]};
}

double VoidFraction::total_solids_volume() const {
  return solids_volume_;
}

void VoidFraction::sum_cells(std::span<double> field) const {
  if (cut_ == nullptr) {
    halo_.reverse_sum_cells(field);
    return;
  }
  const HaloField f{GasLattice::cells, field};
  cut_->reverse_sum(std::span<const HaloField>(&f, 1));
}

void VoidFraction::sum_cells(std::span<Vec3> field) const {
  if (cut_ == nullptr) {
    halo_.reverse_sum_cells(field);
    return;
  }
  const HaloField f{GasLattice::cells, std::span<double>(field.data()->data(), 3 * field.size()),
                    3};
  cut_->reverse_sum(std::span<const HaloField>(&f, 1));
}

double VoidFraction::sum_over_owned(const std::vector<double>& per_cell) const {
  if (cut_ == nullptr)
    return halo_.sum_over_cells(std::accumulate(per_cell.begin(), per_cell.end(), 0.0));
  const int sx = stored_.hi[0] - stored_.lo[0], sy = stored_.hi[1] - stored_.lo[1];
  double sum = 0;
  for (int k = owned_.lo[2]; k < owned_.hi[2]; ++k)
    for (int j = owned_.lo[1]; j < owned_.hi[1]; ++j)
      for (int i = owned_.lo[0]; i < owned_.hi[0]; ++i)
        sum +=
            per_cell[linear_index(i - stored_.lo[0], j - stored_.lo[1], k - stored_.lo[2], sx, sy)];
  return halo_.communicator().sum(sum);
}

}  // namespace rodbed
