// What a decomposition would cost a run per DEM step: the balance of the work, and the halo
// traffic each rank would have (ghost rods, neighbours, bytes and messages).
#pragma once

#include <cstddef>
#include <span>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/rod_pack.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed::app {

// A ghost's forward update is what the refresh sends: its kGhost fields (id, shape, position,
// orientation, axis, velocity, omega: 140 bytes, dem/rod_fields.hpp); the reverse sum returns
// force and torque, 6 doubles.
inline std::size_t ghost_update_bytes() {
  return packed_rod_bytes(kGhost);
}
inline constexpr std::size_t kGhostReturnBytes = 6 * sizeof(double);
// A neighbour gets one message of ghost updates and sends one of force sums back per step.
inline constexpr int kMessagesPerNeighbour = 2;

struct PartitionStats {
  double imbalance = 1;  // max / mean of the blocks' costs
  long long rods_min = 0, rods_max = 0, rods_total = 0;
  double ghosts_mean = 0;  // rods owned elsewhere whose centre is within the ghost width
  long long ghosts_max = 0;
  double neighbours_mean = 0;
  long long neighbours_max = 0;
  double bytes_mean = 0, bytes_max = 0;  // per DEM step, per rank
  double messages_mean = 0, messages_max = 0;
  // The gas grid cut along the same blocks (cfd/gas_halo.hpp): owned cells per rank, and the
  // ghost points each refresh of a field receives (cells; faces of the three components).
  long long gas_cells_min = 0, gas_cells_max = 0;
  int gas_ghost_layers = 0;
  double gas_ghost_cells_mean = 0, gas_ghost_faces_mean = 0;
  long long gas_ghost_cells_max = 0, gas_ghost_faces_max = 0;
};

// D may be any rank's decomposition (each holds every block); CENTRES are the rods' centres.
[[nodiscard]] PartitionStats partition_stats(const Decomposition& d, std::span<const Vec3> centres,
                                             std::span<const double> cell_cost);

}  // namespace rodbed::app
