#include "rodbed/dem/performance.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace rodbed {

std::string performance_line(double wall_s, long long steps, std::size_t n) {
  const double sps = wall_s > 0 ? double(steps) / wall_s : 0.0;
  return fmt::format(
      "Performance: {:.3f} s for {} steps of {} rods: {:.1f} steps/s, {:.4g} rod-steps/s, {} "
      "threads",
      wall_s, steps, n, sps, sps * double(n), omp_get_max_threads());
}

}  // namespace rodbed
