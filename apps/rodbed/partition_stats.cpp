#include "partition_stats.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "rodbed/cfd/gas_halo.hpp"
#include "rodbed/cfd/grid.hpp"

namespace rodbed::app {
namespace {

double mean(const std::vector<long long>& v) {
  return static_cast<double>(std::accumulate(v.begin(), v.end(), 0LL)) /
         static_cast<double>(v.size());
}

long long largest(const std::vector<long long>& v) {
  return *std::max_element(v.begin(), v.end());
}

// The gas cells each block owns and the ghost points it holds around them.
void add_gas_stats(const Decomposition& d, PartitionStats& s) {
  const auto ranks = static_cast<std::size_t>(d.ranks());
  const int layers = gas_ghost_layers(d);
  std::vector<long long> owned(ranks), ghost_cells(ranks), ghost_faces(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    const CellBlock& block = d.cell_blocks()[r];
    const CellBlock stored = Grid::ghosted_block(block, d.grid_cells(), layers);
    owned[r] = block.count();
    ghost_cells[r] = stored.count() - block.count();
    for (const GasLattice l : {GasLattice::x_faces, GasLattice::y_faces, GasLattice::z_faces})
      ghost_faces[r] +=
          stored_points(stored, l).count() - owned_points(block, d.grid_cells(), l).count();
  }
  s.gas_ghost_layers = layers;
  s.gas_cells_min = *std::min_element(owned.begin(), owned.end());
  s.gas_cells_max = largest(owned);
  s.gas_ghost_cells_mean = mean(ghost_cells);
  s.gas_ghost_cells_max = largest(ghost_cells);
  s.gas_ghost_faces_mean = mean(ghost_faces);
  s.gas_ghost_faces_max = largest(ghost_faces);
}

}  // namespace

PartitionStats partition_stats(const Decomposition& d, std::span<const Vec3> centres,
                               std::span<const double> cell_cost) {
  const auto ranks = static_cast<std::size_t>(d.ranks());
  std::vector<long long> rods(ranks, 0), ghosts(ranks, 0), neighbours(ranks, 0);
  for (const Vec3& x : centres) {
    const int owner = d.owner_of(x);
    ++rods[static_cast<std::size_t>(owner)];
    for (int r = 0; r < d.ranks(); ++r)
      if (r != owner && d.within_ghost_width_of(r, x)) ++ghosts[static_cast<std::size_t>(r)];
  }
  for (int r = 0; r < d.ranks(); ++r) {
    const Decomposition mine = Decomposition::from_cell_blocks(
        d.domain_lo(), d.domain_hi(), d.grid_cells(), d.ghost_width(), d.cell_blocks(), r);
    neighbours[static_cast<std::size_t>(r)] = static_cast<long long>(mine.neighbours().size());
  }
  PartitionStats s;
  s.imbalance = Decomposition::imbalance(d.block_costs(cell_cost));
  s.rods_min = *std::min_element(rods.begin(), rods.end());
  s.rods_max = largest(rods);
  s.rods_total = std::accumulate(rods.begin(), rods.end(), 0LL);
  s.ghosts_mean = mean(ghosts);
  s.ghosts_max = largest(ghosts);
  s.neighbours_mean = mean(neighbours);
  s.neighbours_max = largest(neighbours);
  const auto bytes_per_ghost = static_cast<double>(ghost_update_bytes() + kGhostReturnBytes);
  s.bytes_mean = bytes_per_ghost * s.ghosts_mean;
  s.bytes_max = bytes_per_ghost * static_cast<double>(s.ghosts_max);
  s.messages_mean = kMessagesPerNeighbour * s.neighbours_mean;
  s.messages_max = kMessagesPerNeighbour * static_cast<double>(s.neighbours_max);
  add_gas_stats(d, s);
  return s;
}

}  // namespace rodbed::app
