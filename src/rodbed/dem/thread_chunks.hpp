// Fixed contiguous work chunks per thread, so results depend only on the thread count (not on
// the OpenMP runtime's schedule): the basis of bit-identical runs.
#pragma once

#include <cstddef>

namespace rodbed {

struct Chunk {
  std::size_t begin, end;
};

inline Chunk thread_chunk(std::size_t n, int thread, int threads) {
  const std::size_t t = static_cast<std::size_t>(thread);
  const std::size_t nt = static_cast<std::size_t>(threads);
  return {n * t / nt, n * (t + 1) / nt};
}

}  // namespace rodbed
