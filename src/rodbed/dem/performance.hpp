// A one-line performance summary of a DEM-driven run, in the manner of LAMMPS's "Performance:".
#pragma once

#include <cstddef>
#include <string>

namespace rodbed {

// "Performance: <wall> s for <steps> steps of <n> rods: <steps/s> steps/s, <n steps/s>
// rod-steps/s, <threads> threads" (", <processes> processes x <threads> threads" over several)
std::string performance_line(double wall_s, long long steps, std::size_t n, int threads,
                             int processes = 1);

}  // namespace rodbed
