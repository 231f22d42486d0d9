#include "rodbed/parallel/halo.hpp"

#include <stdexcept>

#include "rodbed/core/byte_buffer.hpp"

namespace rodbed {

// The grid has no ghost layer yet (the gas runs whole on every process), so a deposit is summed
// over all processes and the ghost exchange has nothing to move; the rods' reverse sum follows
// the plan of the last build.

void Halo::reverse_sum_rods(std::span<Vec3> a, std::span<Vec3> b, std::size_t n_owned) const {
  const RodGhostPlan& plan = rod_plan_;
  if (!plan.peers.empty()) {
    const std::size_t np = plan.peers.size();
    std::vector<ByteBuffer> send(np);
    std::vector<std::size_t> back_bytes(np);
    for (std::size_t k = 0; k < np; ++k) {
      for (std::size_t g = plan.received[k].first; g < plan.received[k].second; ++g)
        for (const auto* v : {&a, &b})
          for (int c = 0; c < 3; ++c) send[k].put((*v)[g][c]);
      back_bytes[k] = plan.sent[k].size() * 6 * sizeof(double);
    }
    std::vector<ByteBuffer> back = comm_.exchange(plan.peers, send, back_bytes);
    for (std::size_t k = 0; k < np; ++k)
      for (const std::uint32_t i : plan.sent[k])
        for (auto* v : {&a, &b})
          for (int c = 0; c < 3; ++c) (*v)[i][c] += back[k].get<double>();
  }
  for (std::size_t i = n_owned; i < a.size(); ++i) a[i] = Vec3::Zero();
  for (std::size_t i = n_owned; i < b.size(); ++i) b[i] = Vec3::Zero();
}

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
void Halo::reverse_sum_cells(std::span<double> field) const {
  if (comm_.size() == 1) return;
  if (decomposition_.ranks() > 1)
    throw std::logic_error("reverse_sum_cells: the gas grid cut over processes has no ghost cells");
  comm_.sum_in_place(field);
}

void Halo::reverse_sum_cells(std::span<Vec3> field) const {
  if (field.empty()) return;
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three packed doubles");
  reverse_sum_cells(std::span<double>(field.data()->data(), 3 * field.size()));
}
void Halo::exchange_ghost_cells(std::span<double> /*field*/) const {}
void Halo::exchange_ghost_cells(std::span<Vec3> /*field*/) const {}

}  // namespace rodbed
