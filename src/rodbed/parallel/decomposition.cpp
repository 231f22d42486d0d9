#include "rodbed/parallel/decomposition.hpp"

#include <algorithm>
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

Decomposition Decomposition::from_cell_blocks(const Vec3& domain_lo, const Vec3& domain_hi,
                                              const std::array<int, 3>& cells, double ghost_width,
                                              std::vector<CellBlock> blocks, int rank) {
  Decomposition d = whole(domain_lo, domain_hi, cells, ghost_width);
  d.domain_lo_ = domain_lo;
  d.domain_hi_ = domain_hi;
  d.ranks_ = static_cast<int>(blocks.size());
  d.rank_ = rank;
  d.cell_blocks_ = std::move(blocks);
  d.cells_ = d.cell_blocks_[static_cast<std::size_t>(rank)];
  d.block_ = d.block_of(rank);
  for (int r = 0; r < d.ranks_; ++r) {
    if (r == rank) continue;
    const SpatialBlock b = d.block_of(r);
    double gap2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double g = std::max({0.0, b.lo[a] - d.block_.hi[a], d.block_.lo[a] - b.hi[a]});
      gap2 += g * g;
    }
    if (gap2 <= ghost_width * ghost_width) d.neighbours_.push_back(r);
  }
  return d;
}

SpatialBlock Decomposition::block_of(int r) const {
  if (ranks_ == 1) return block_;
  const CellBlock& c = cell_blocks_[static_cast<std::size_t>(r)];
  SpatialBlock b;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    const double h = (domain_hi_[a] - domain_lo_[a]) / grid_cells_[ua];
    b.lo[a] = domain_lo_[a] + h * c.lo[ua];
    b.hi[a] = c.hi[ua] == grid_cells_[ua] ? domain_hi_[a] : domain_lo_[a] + h * c.hi[ua];
    b.at_upper_face[ua] = c.hi[ua] == grid_cells_[ua];
  }
  return b;
}

bool Decomposition::within_ghost_width_of(int r, const Vec3& x) const {
  const SpatialBlock b = block_of(r);
  double gap2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double g = std::max({0.0, b.lo[a] - x[a], x[a] - b.hi[a]});
    gap2 += g * g;
  }
  return gap2 <= ghost_width_ * ghost_width_;
}

bool Decomposition::owns(const Vec3& x) const {
  return ranks_ == 1 || owner_of(x) == rank_;  // one block owns everything
}

int Decomposition::owner_of(const Vec3& x) const {
  if (ranks_ == 1) return 0;
  Vec3 c = x;
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(c[a], domain_lo_[a], domain_hi_[a]);
  for (int r = 0; r < ranks_; ++r)
    if (block_of(r).contains(c)) return r;
  return 0;
}

}  // namespace rodbed
