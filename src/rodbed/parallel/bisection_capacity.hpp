// Which rank counts recursive bisection can give blocks at least the ghost width thick. A box is
// measured in units: along an axis with L cells and a thinnest side of w cells it has floor(L/w)
// units (1 when it cannot be cut). Bisection halves n ranks into n/2 and n - n/2, so a box fits n
// blocks when some axis can be cut with room for both halves, recursively: more than the product
// of the units is never possible, but not everything up to it either (3 x 3 units do not fit 8
// blocks: each half of 4 needs two of the three columns). The answer depends on the grid and the
// ghost width only, never on the costs, so a rank count that works once works for every re-cut.
#pragma once

#include <array>
#include <map>
#include <string>

#include "rodbed/parallel/cell_grid.hpp"

namespace rodbed {

using Units = std::array<long long, 3>;

class BisectionCapacity {
 public:
  BisectionCapacity(const CellGrid& grid, double ghost_width);

  // The thinnest side a cut may leave along each axis (cells).
  [[nodiscard]] const std::array<int, 3>& thinnest() const { return thinnest_; }
  // Units of a box of `lengths` cells.
  [[nodiscard]] Units units(const std::array<int, 3>& lengths) const;
  // Whether a box of `u` units can be bisected into `ranks` blocks.
  [[nodiscard]] bool fits(const Units& u, long long ranks);
  // The fewest units along `axis` (the others as in u) that fit `ranks` blocks; `limit` + 1 when
  // even `limit` do not.
  [[nodiscard]] long long fewest_units(int axis, const Units& u, long long ranks, long long limit);
  // The message for a rank count that the whole grid does not fit.
  [[nodiscard]] std::string refusal(long long ranks);

 private:
  CellGrid grid_;
  double ghost_width_;
  std::array<int, 3> thinnest_{1, 1, 1};
  std::map<std::array<long long, 4>, bool> known_;  // (units, ranks) -> fits
};

}  // namespace rodbed
