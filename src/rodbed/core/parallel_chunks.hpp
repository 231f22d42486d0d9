// Deterministic OpenMP work sharing for the coupling and the gas solver: [0, n) is cut into one
// contiguous range per thread, the same for the same n and thread count, and per-thread partial
// sums are combined in thread order. A run is then bit-identical at a given thread count; with
// one thread the sums are taken in the serial order.
#pragma once

#include <cstddef>
#include <utility>

namespace rodbed {

// Range [first, last) of part p of n items cut into `parts` nearly equal contiguous ranges.
inline std::pair<std::size_t, std::size_t> chunk_range(std::size_t n, int parts, int p) {
  const auto np = static_cast<std::size_t>(parts);
  const auto ip = static_cast<std::size_t>(p);
  return {n * ip / np, n * (ip + 1) / np};
}

}  // namespace rodbed
