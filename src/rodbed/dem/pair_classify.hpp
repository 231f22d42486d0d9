// The first pass of the contact loop: for each listed pair, the closest points of the two shafts
// (closest_shaft_parameters) and whether the rods touch, may touch within half a step (near) or
// are apart. With AVX2 four pairs go at once: their rods' records are loaded whole and
// transposed in registers, because indexed (gather) loads are slow on the AMD cores these runs
// use and compilers do not vectorise the loop by themselves.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rodbed {

enum PairKind : std::uint8_t { kPairApart = 0, kPairNear = 1, kPairTouching = 2 };

// `geom`: per rod 8 doubles x y z px py pz h R (centre, unit axis, half shaft, radius), indexed
// by the entries of owner/partner. Pair k gets t_i[k], t_j[k] (closest-point parameters along
// the shafts, lengths) and kind[k]: touching when the shaft distance is below R_i + R_j, near
// when it is below R_i + R_j + near_gap and not zero.
void classify_pairs(const double* geom, const std::uint32_t* owner, const std::uint32_t* partner,
                    std::size_t count, double near_gap, double* t_i, double* t_j,
                    std::uint8_t* kind);

// The same with the scalar closest_shaft_parameters() for every pair (the reference of the
// tests, and the path of builds without AVX2).
void classify_pairs_scalar(const double* geom, const std::uint32_t* owner,
                           const std::uint32_t* partner, std::size_t count, double near_gap,
                           double* t_i, double* t_j, std::uint8_t* kind);

}  // namespace rodbed
