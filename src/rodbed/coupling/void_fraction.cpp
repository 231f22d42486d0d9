#include "rodbed/coupling/void_fraction.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include <omp.h>

#include "rodbed/core/parallel_chunks.hpp"

namespace rodbed {

VoidFraction::VoidFraction(const std::vector<RodShape>& shapes, Halo halo, const GasHalo* cut)
    : halo_(std::move(halo)), cut_(cut) {
  patterns_.reserve(shapes.size());
  for (const RodShape& s : shapes)
    patterns_.push_back(SatellitePattern::of_rod(s.radius, s.shaft_length));
}

void VoidFraction::deposit(const ParticleStore& ps, GasFields& fields) {
  const Grid& g = fields.grid;
  owned_ = g.owned;
  stored_ = g.stored;
  const std::size_t n = ps.n_owned;
  const std::size_t cells = g.cells();
  cell_.resize(n * kSatellites);
  solids_.resize(cells);
  momentum_.resize(cells);
  const double vc = g.cell_volume();
  const Vec3 inverse_spacing = g.inverse_spacing();
  // Each thread deposits a contiguous range of rods into its own cell sums; the sums are then
  // added in thread order (deterministic; one thread adds in rod order, as a serial loop does).
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (partial_.size() < threads) partial_.resize(threads);
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    CellSums& mine = partial_[static_cast<std::size_t>(t)];
    mine.solids.assign(cells, 0.0);
    mine.momentum.assign(cells, Vec3::Zero());
    const auto [first, last] = chunk_range(n, nt, t);
    for (std::size_t i = first; i < last; ++i) {
      const auto sh = static_cast<std::size_t>(ps.shape[i]);
      const SatellitePattern& p = patterns_[sh];
      const double share = ps.shapes[sh].volume / kSatellites;
      const Mat3 rot = ps.orientation[i].toRotationMatrix();
      for (int k = 0; k < kSatellites; ++k) {
        const Vec3 r = rot * p.body[static_cast<std::size_t>(k)];
        const std::size_t ci = g.nearest_cell(ps.position[i] + r, inverse_spacing);
        cell_[slot(i, k)] = static_cast<std::uint32_t>(ci);
        mine.solids[ci] += share;
        // the satellite moves with the rigid rod: v + omega x r (docs/model.md section 6)
        mine.momentum[ci] += share * (ps.velocity[i] + ps.omega[i].cross(r));
      }
    }
#pragma omp barrier
    const auto [c0, c1] = chunk_range(cells, nt, t);
    for (std::size_t c = c0; c < c1; ++c) {
      double solids = 0;
      Vec3 momentum = Vec3::Zero();
      for (std::size_t q = 0; q < static_cast<std::size_t>(nt); ++q) {
        solids += partial_[q].solids[c];
        momentum += partial_[q].momentum[c];
      }
      solids_[c] = solids;
      momentum_[c] = momentum;
    }
  }
  // Satellites in another process's cells: their volume and momentum to the owners.
  sum_cells(solids_);
  sum_cells(momentum_);
  const auto n_cells = static_cast<long long>(cells);
#pragma omp parallel for schedule(static)
  for (long long cc = 0; cc < n_cells; ++cc) {
    const auto c = static_cast<std::size_t>(cc);
    const double solids = solids_[c];
    fields.voidage[c] = 1.0 - solids / vc;
    fields.solids_velocity[c] = solids > 0 ? Vec3(momentum_[c] / solids) : Vec3::Zero();
  }
}

Vec3 VoidFraction::satellite_position(const ParticleStore& ps, std::size_t i, int k) const {
  const SatellitePattern& p = patterns_[static_cast<std::size_t>(ps.shape[i])];
  return ps.position[i] +
         ps.orientation[i].toRotationMatrix() * p.body[static_cast<std::size_t>(k)];
}

double VoidFraction::total_solids_volume() const {
  return sum_over_owned(solids_);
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
