// Index arithmetic shared by the gas solver's files: faces of component d of the staggered
// grid form an n + e_d lattice, stored x-fastest exactly as GasFields::u/v/w_index do.
#pragma once

#include <array>
#include <cstddef>

namespace rodbed::staggered {

using Index3 = std::array<int, 3>;

inline Index3 face_dims(const Index3& n, int d) {
  Index3 f = n;
  f[static_cast<std::size_t>(d)] += 1;
  return f;
}

inline std::size_t linear(const Index3& dims, const Index3& ijk) {
  const auto n0 = static_cast<std::size_t>(dims[0]);
  const auto n1 = static_cast<std::size_t>(dims[1]);
  return static_cast<std::size_t>(ijk[0]) +
         n0 * (static_cast<std::size_t>(ijk[1]) + n1 * static_cast<std::size_t>(ijk[2]));
}

inline std::size_t count(const Index3& dims) {
  return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
         static_cast<std::size_t>(dims[2]);
}

inline Index3 shifted(Index3 ijk, int d, int by) {
  ijk[static_cast<std::size_t>(d)] += by;
  return ijk;
}

// Calls f(ijk) for every point of a dims lattice, x fastest.
template <class F>
void for_each(const Index3& dims, F&& f) {
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) f(Index3{i, j, k});
}

// Calls f(j, k) for every row (j, k) of a dims lattice, the rows shared among the threads of an
// enclosing parallel region as a parallel for's static split shares them, with no barrier at
// the end (one thread outside a region does every row). f must write only what belongs to its
// row, so the result does not depend on the thread count. Its loops along x then run over
// contiguous memory with their offsets computed once per row. One region for several loops
// saves a fork and join per loop, about 3 us on two threads, against 5-20 us of work in a loop
// of the paper's grid. Not inlined: loops of lambdas written inside a region compiled slower
// than in their own function.
template <class F>
[[gnu::noinline]] void for_each_row_shared(const Index3& dims, const F& f) {
  const int rows = dims[1] * dims[2];
#pragma omp for schedule(static) nowait
  for (int r = 0; r < rows; ++r) f(r % dims[1], r / dims[1]);
}

}  // namespace rodbed::staggered
