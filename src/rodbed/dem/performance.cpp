#include "rodbed/dem/performance.hpp"

#include <fmt/format.h>

namespace rodbed {

std::string performance_line(double wall_s, long long steps, std::size_t n, int threads,
                             int processes) {
  const double sps = wall_s > 0 ? double(steps) / wall_s : 0.0;
  const std::string workers = processes > 1
                                  ? fmt::format("{} processes x {} threads", processes, threads)
                                  : fmt::format("{} threads", threads);
  return fmt::format(
      "Performance: {:.3f} s for {} steps of {} rods: {:.1f} steps/s, {:.4g} rod-steps/s, {}",
      wall_s, steps, n, sps, sps * double(n), workers);
}

}  // namespace rodbed
