#include "rodbed/parallel/halo.hpp"

namespace rodbed {

// One process: no ghost rods past n_owned are created and the grid has no ghost layer, so the
// reverse sums and exchanges have nothing to move.

void Halo::reverse_sum_rods(std::span<Vec3> values, std::size_t n_owned) const {
  for (std::size_t i = n_owned; i < values.size(); ++i) values[i] = Vec3::Zero();
}
void Halo::reverse_sum_cells(std::span<double> /*field*/) const {}
void Halo::reverse_sum_cells(std::span<Vec3> /*field*/) const {}
void Halo::exchange_ghost_cells(std::span<double> /*field*/) const {}
void Halo::exchange_ghost_cells(std::span<Vec3> /*field*/) const {}

}  // namespace rodbed
