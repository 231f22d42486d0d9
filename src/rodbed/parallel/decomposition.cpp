#include "rodbed/parallel/decomposition.hpp"

#include <string>

#include "rodbed/core/error.hpp"

namespace rodbed {

bool SpatialBlock::contains(const Vec3& x) const {
  for (int a = 0; a < 3; ++a) {
    if (x[a] < lo[a]) return false;
    if (at_upper_face[static_cast<std::size_t>(a)] ? x[a] > hi[a] : x[a] >= hi[a]) return false;
  }
  return true;
}

Decomposition Decomposition::whole(const Vec3& domain_lo, const Vec3& domain_hi,
                                   const std::array<int, 3>& cells, double ghost_width) {
  for (int a = 0; a < 3; ++a) {
    if (!(domain_hi[a] > domain_lo[a]))
      throw InputError("", "domain.size", "the domain must have a positive extent on every axis");
    if (cells[static_cast<std::size_t>(a)] < 1)
      throw InputError("", "gas.cells", "every axis needs at least one gas cell");
  }
  if (!(ghost_width >= 0))
    throw InputError("", "ghost width", "must be >= 0 (the longest rod plus the skin)");
  Decomposition d;
  d.block_.lo = domain_lo;
  d.block_.hi = domain_hi;
  d.cells_.hi = cells;
  d.grid_cells_ = cells;
  d.ghost_width_ = ghost_width;
  return d;
}

bool Decomposition::owns(const Vec3& /*x*/) const {
  return ranks_ == 1;  // one block owns everything, inside the domain or not
}

int Decomposition::owner_of(const Vec3& /*x*/) const {
  return 0;
}

}  // namespace rodbed
