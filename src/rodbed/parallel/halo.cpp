#include "rodbed/parallel/halo.hpp"

#include "rodbed/core/byte_buffer.hpp"

namespace rodbed {

// The grid has no ghost layer yet (the gas runs whole on every process), so the cell exchanges
// have nothing to move; the rods' reverse sum follows the plan of the last build.

void Halo::reverse_sum_rods(std::span<Vec3> values, std::size_t n_owned) const {
  const RodGhostPlan& plan = rod_plan_;
  if (!plan.peers.empty()) {
    std::vector<ByteBuffer> send(plan.peers.size());
    for (std::size_t k = 0; k < plan.peers.size(); ++k)
      for (std::size_t g = plan.received[k].first; g < plan.received[k].second; ++g)
        for (int a = 0; a < 3; ++a) send[k].put(values[g][a]);
    std::vector<ByteBuffer> back = comm_.exchange(plan.peers, send);
    for (std::size_t k = 0; k < plan.peers.size(); ++k)
      for (const std::uint32_t i : plan.sent[k])
        for (int a = 0; a < 3; ++a) values[i][a] += back[k].get<double>();
  }
  for (std::size_t i = n_owned; i < values.size(); ++i) values[i] = Vec3::Zero();
}
void Halo::reverse_sum_cells(std::span<double> /*field*/) const {}
void Halo::reverse_sum_cells(std::span<Vec3> /*field*/) const {}
void Halo::exchange_ghost_cells(std::span<double> /*field*/) const {}
void Halo::exchange_ghost_cells(std::span<Vec3> /*field*/) const {}

}  // namespace rodbed
