// The exact test of the neighbour-list build: which candidate partners of a rod have shafts
// that come within R_a + R_b + skin of its own (closest_shaft_parameters). With AVX2 four
// candidates go at once, as in pair_classify.hpp; a candidate whose distance lies within a
// relative 1e-6 of the reach is decided by the scalar test, so both give the same list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rodbed {

// `geom`: per slot 8 doubles x y z px py pz h R (centre, unit axis, half shaft, radius), as in
// pair_classify.hpp. Appends to `within`, in the order of `candidates`, those candidate slots b
// whose shaft distance to slot a's is below R_a + R_b + skin.
void shafts_within_reach(const double* geom, std::uint32_t a, const std::uint32_t* candidates,
                         std::size_t count, double skin, std::vector<std::uint32_t>& within);

// The same with the scalar closest_shaft_parameters() for every candidate (the reference of the
// tests, and the path of builds without AVX2).
void shafts_within_reach_scalar(const double* geom, std::uint32_t a,
                                const std::uint32_t* candidates, std::size_t count, double skin,
                                std::vector<std::uint32_t>& within);

}  // namespace rodbed
