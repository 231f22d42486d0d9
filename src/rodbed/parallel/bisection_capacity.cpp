#include "rodbed/parallel/bisection_capacity.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <fmt/format.h>

namespace rodbed {

BisectionCapacity::BisectionCapacity(const CellGrid& grid, double ghost_width)
    : grid_(grid), ghost_width_(ghost_width) {
  for (int a = 0; a < 3; ++a)
    thinnest_[static_cast<std::size_t>(a)] = grid.cells_spanning(a, ghost_width);
}

Units BisectionCapacity::units(const std::array<int, 3>& lengths) const {
  Units u{};
  for (std::size_t a = 0; a < 3; ++a) u[a] = std::max(1, lengths[a] / thinnest_[a]);
  return u;
}

bool BisectionCapacity::fits(const Units& u, long long ranks) {
  if (ranks <= 1) return true;
  // The product in double: three large axes could overflow 64 bits.
  if (static_cast<double>(u[0]) * static_cast<double>(u[1]) * static_cast<double>(u[2]) <
      static_cast<double>(ranks))
    return false;
  if (std::max({u[0], u[1], u[2]}) >= ranks) return true;  // slabs along that axis
  const std::array<long long, 4> key{u[0], u[1], u[2], ranks};
  if (const auto it = known_.find(key); it != known_.end()) return it->second;
  const long long lower = ranks / 2, upper = ranks - lower;
  bool ok = false;
  for (int a = 0; a < 3 && !ok; ++a) {
    const long long m = u[static_cast<std::size_t>(a)];
    if (m < 2) continue;
    const long long lo = fewest_units(a, u, lower, m - 1);
    if (lo > m - 1) continue;
    ok = fewest_units(a, u, upper, m - lo) <= m - lo;
  }
  known_[key] = ok;
  return ok;
}

long long BisectionCapacity::fewest_units(int axis, const Units& u, long long ranks,
                                          long long limit) {
  const auto a = static_cast<std::size_t>(axis);
  const double others = static_cast<double>(u[(a + 1) % 3]) * static_cast<double>(u[(a + 2) % 3]);
  // Fewer units than ranks / (units of the other axes) cannot hold them; more never hurts, so
  // the first that fits is the fewest.
  Units v = u;
  for (v[a] = std::max(1LL, static_cast<long long>(std::ceil(static_cast<double>(ranks) / others)));
       v[a] <= limit; ++v[a])
    if (fits(v, ranks)) return v[a];
  return limit + 1;
}

std::string BisectionCapacity::refusal(long long ranks) {
  const Units u = units(grid_.cells);
  const long long most = u[0] * u[1] * u[2];
  long long best = std::min(ranks - 1, most);
  // The largest count that does fit, looked for a little way down (the product usually does).
  const long long floor_of_search = std::max(1LL, best - 1000);
  while (best > floor_of_search && !fits(u, best)) --best;
  const std::string suggestion =
      fits(u, best) ? fmt::format("use at most {} ranks", best) : "use fewer ranks";
  return fmt::format(
      "{} ranks asked for, but the gas grid of {} x {} x {} cells ({:.3g} x {:.3g} x {:.3g} mm) "
      "holds at most {} blocks at least the ghost width ({:.3g} mm) thick ({} x {} x {} side by "
      "side){}; {}",
      ranks, grid_.cells[0], grid_.cells[1], grid_.cells[2], 1e3 * grid_.cell_size(0),
      1e3 * grid_.cell_size(1), 1e3 * grid_.cell_size(2), most, 1e3 * ghost_width_, u[0], u[1],
      u[2],
      ranks <= most ? ", and recursive bisection (halving the ranks at every cut) cannot make "
                      "that many"
                    : "",
      suggestion);
}

}  // namespace rodbed
