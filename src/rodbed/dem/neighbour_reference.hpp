// What the neighbour list's last build was made from, beyond the rods themselves: their
// positions and axes at that build (the skin test measures from them and the pairs, their
// order and the cell order of the slots follow from them) and the contact loop's split over
// threads chosen at that build. With the contact records it lets a restart rebuild exactly the
// list the saved run had, so saving state never changes a trajectory (DemSystem).
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct NeighbourReference {
  std::vector<Vec3> position;  // per rod, in the store's order, at the last build
  std::vector<Vec3> axis;
  // Slot bounds of the contact loop's threads ([t], [t + 1]), threads + 1 entries; empty when
  // not yet chosen for this build.
  // For a bed spread over processes (DemSystem::gather): every process's split, one after the
  // other in rank order, and the cut the processes had, six cell indices (lo, hi) per rank.
  std::vector<std::int64_t> force_chunks;
  std::int64_t ranks = 1;
  std::vector<std::int64_t> cell_blocks;
  [[nodiscard]] bool empty() const { return position.empty(); }
};

}  // namespace rodbed
