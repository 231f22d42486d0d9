// The exchanges between a block and its neighbours (decomposition.hpp): ghost copies of the
// neighbours' rods and gas cells within the ghost width, and the reverse sums that return what
// was accumulated on ghosts to their owners, so that no field or force depends on where the cuts
// lie (satellite volume deposited into a ghost cell is added into the owner's cell, never lumped
// into the rod's own cell; a contact force on a ghost rod is added to its owner's, keeping
// Newton's third law exact across a cut). Ghost-ghost pairs are never listed, and forces reach
// ghosts only to be reverse-summed. With one process there are no ghosts: every exchange leaves
// its data as it is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {

// Which rods a process copies to each neighbour as ghosts and where the neighbours' copies sit
// here, chosen at each neighbour-list build (dem/rod_distribution.hpp).
struct RodGhostPlan {
  std::vector<int> peers;                        // neighbour ranks, ascending
  std::vector<std::vector<std::uint32_t>> sent;  // per peer: indices of owned rods sent to it
  std::vector<std::pair<std::size_t, std::size_t>> received;  // per peer: ghosts [first, end)
  std::vector<std::size_t> received_bytes;  // per peer: the size of its ghosts' refresh
  [[nodiscard]] std::size_t ghosts() const {
    std::size_t n = 0;
    for (const auto& [first, end] : received) n += end - first;
    return n;
  }
};

class Halo {
 public:
  Halo(const Decomposition& decomposition, const Communicator& comm)
      : decomposition_(decomposition), comm_(comm) {}
  // One process that owns everything, for a part used on its own (a test, a tool).
  static Halo one_process() { return {Decomposition(), Communicator::single()}; }

  [[nodiscard]] const Decomposition& decomposition() const { return decomposition_; }
  [[nodiscard]] const Communicator& communicator() const { return comm_; }
  [[nodiscard]] const RodGhostPlan& rod_plan() const { return rod_plan_; }
  void set_rod_plan(RodGhostPlan plan) { rod_plan_ = std::move(plan); }

  // Per-rod values of the owned rods [0, n_owned) followed by the ghosts: the ghosts' values
  // added into their owners' (on the owning process) and the ghosts' reset to zero. A rod's
  // owner adds the copies' values in ascending order of the ranks that hold them, so the sum
  // is the same in every run at this process count.
  void reverse_sum_rods(std::span<Vec3> values, std::size_t n_owned) const;
  // Two such arrays (force and torque) in one message per neighbour.
  void reverse_sum_rods(std::span<Vec3> a, std::span<Vec3> b, std::size_t n_owned) const;
  // A cell field over the owned cells and a ghost layer: ghost-cell contributions added into
  // the owners' cells (deposits), then the owners' values copied back into the ghosts. While
  // the gas grid is whole on every process (one block: the gas is not cut yet), each process
  // holds every cell, and the fields of all processes are added cell by cell in rank order, so
  // every process ends with the same sums, whatever rods it owns.
  void reverse_sum_cells(std::span<double> field) const;
  void reverse_sum_cells(std::span<Vec3> field) const;
  // A sum over the cells of this process's field (a total solids volume, a count of cells): over
  // every process's owned cells, or this process's alone while every process holds every cell.
  [[nodiscard]] double sum_over_cells(double local) const {
    return cells_whole_everywhere() ? local : comm_.sum(local);
  }
  [[nodiscard]] std::size_t sum_over_cells(std::size_t local) const {
    return cells_whole_everywhere() ? local : comm_.sum(local);
  }
  [[nodiscard]] bool cells_whole_everywhere() const { return decomposition_.ranks() == 1; }
  // Owners' values into the ghost layer (for stencils and interpolation at rods near a cut).
  void exchange_ghost_cells(std::span<double> field) const;
  void exchange_ghost_cells(std::span<Vec3> field) const;

 private:
  Decomposition decomposition_;
  Communicator comm_;
  RodGhostPlan rod_plan_;
};

}  // namespace rodbed
