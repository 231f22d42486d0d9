// Void fraction and mean rod velocity per gas cell from the satellite points (Mahajan et al.
// 2018, section 5.3; docs/model.md section 6). Every satellite adds V_p / 16 to the cell
// that contains it; a satellite outside the grid box is counted in the nearest cell, so the
// solids volume on the grid always equals the total rod volume. The per-satellite cells are
// kept, because the drag reaction goes back to the gas with the same weights. Deposits that fall
// into another process's cells go through the halo's reverse sum into their owners
// (parallel/halo.hpp; on a gas grid cut over the processes, its ghost cells: cfd/gas_halo.hpp),
// so the field does not depend on the decomposition.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/cfd/gas_halo.hpp"
#include "rodbed/coupling/thread_cell_sums.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/parallel/halo.hpp"
#include "rodbed/shape/satellite_points.hpp"

namespace rodbed {

class VoidFraction {
 public:
  // CUT: the gas grid's exchanges where it is cut over the processes (null while the grid is
  // whole on every process: the deposits are then summed over all of them through HALO).
  explicit VoidFraction(const std::vector<RodShape>& shapes, Halo halo = Halo::one_process(),
                        const GasHalo* cut = nullptr);

  // Fills fields.voidage = 1 - solids / V_cell and fields.solids_velocity (volume-weighted
  // velocity of the satellites in the cell, v + omega x r of their rod; zero in empty cells)
  // from the owned rods.
  void deposit(const ParticleStore& ps, GasFields& fields);

  [[nodiscard]] const SatellitePattern& pattern(std::size_t shape) const {
    return patterns_[shape];
  }
  // Cell index of satellite k of owned rod i (after deposit()).
  [[nodiscard]] std::uint32_t cell(std::size_t i, int k) const { return cell_[slot(i, k)]; }
  // Bit k set where satellite k of owned rod i lies in another cell than satellite k - 1, and
  // bit 0 (after deposit()): the runs of the rod's satellites in one cell.
  [[nodiscard]] std::uint32_t run_starts(std::size_t i) const { return run_starts_[i]; }
  // f(cell, satellites) for each run of owned rod i's satellites in one cell, in satellite
  // order: sums go into a cell once per run, not once per satellite (a chain of stores and
  // reloads of one cell, or a branch per satellite, costs more than the arithmetic).
  template <typename F>
  void for_each_run(std::size_t i, const F& f) const {
    std::uint32_t starts = run_starts(i) | (1U << kSatellites);
    int k = 0;
    while (k < kSatellites) {
      starts &= starts - 1;  // clear bit k, the lowest set
      const int next = std::countr_zero(starts);
      f(cell(i, k), next - k);
      k = next;
    }
  }
  // World position of satellite k of owned rod i in PS, as the deposit computes it.
  [[nodiscard]] Vec3 satellite_position(const ParticleStore& ps, std::size_t i, int k) const;
  [[nodiscard]] const std::vector<double>& solids_volume() const { return solids_; }  // per cell
  [[nodiscard]] double total_solids_volume() const;  // sum over all cells (m^3)
  // Of the last deposit: the sum of this process's rods' volumes (m^3), and the smallest cell
  // voidage of its grid.
  [[nodiscard]] double rods_volume() const { return rods_volume_; }
  [[nodiscard]] double min_voidage() const { return min_voidage_; }
  [[nodiscard]] const Halo& halo() const { return halo_; }
  // Cell values summed over the processes: ghost cells into their owners on a cut grid, every
  // process's whole grid in rank order otherwise; every copy ends with the sum.
  void sum_cells(std::span<double> field) const;
  void sum_cells(std::span<Vec3> field) const;
  // Sum over the cells each process owns of a per-cell count or value (every cell once).
  [[nodiscard]] double sum_over_owned(const std::vector<double>& per_cell) const;
  [[nodiscard]] bool cut() const { return cut_ != nullptr; }
  void set_cut(const GasHalo* cut) { cut_ = cut; }

 private:
  static std::size_t slot(std::size_t i, int k) {
    return i * kSatellites + static_cast<std::size_t>(k);
  }
  std::vector<SatellitePattern> patterns_;
  // A vector per satellite, by coordinate, so that a rod's 16 satellites are rotated and
  // located by loops over the satellites (levers(), the deposit's cell location).
  struct SatelliteVectors {
    alignas(32) std::array<double, kSatellites> x, y, z;
  };
  std::vector<SatelliteVectors> body_points_;  // per shape: the patterns' body-frame points
  // World-frame levers r (rod centre to satellite) of owned rod i in PS.
  [[nodiscard]] SatelliteVectors levers(const ParticleStore& ps, std::size_t i) const;
  Halo halo_;
  const GasHalo* cut_ = nullptr;
  CellBlock owned_, stored_;  // of the grid of the last deposit
  std::vector<std::uint32_t> cell_;
  static_assert(kSatellites <= 16, "run_starts_ holds a bit per satellite");
  std::vector<std::uint16_t> run_starts_;  // per owned rod
  std::vector<double> solids_;
  std::vector<Vec3> momentum_;  // sum of V v per cell
  struct CellSums {
    std::vector<double> solids;
    std::vector<Vec3> momentum;
    CellSpan span;  // the cells added into since the last clear (thread_cell_sums.hpp)
    double rods_volume = 0, cells_solids = 0, min_voidage = 1;  // over the thread's share
  };
  // The voidage and solids velocity of the thread's share of the cells from the summed
  // volumes and momenta, with its share of the diagnostics.
  void voidage_from_sums(GasFields& fields, int threads, int thread);
  double rods_volume_ = 0, solids_volume_ = 0, min_voidage_ = 1;
  std::vector<CellSums> partial_;  // per thread, kept between deposits (no allocation)
};

}  // namespace rodbed
