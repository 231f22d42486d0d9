// Which part of the bed this process owns: a block of the particle domain whose faces lie on
// gas-cell faces, so that the gas cells of the block are exactly the cells it owns; its
// neighbours; and the ghost width (the longest rod plus the neighbour-list skin), within which
// rods and cells of a neighbour are copied here as ghosts. The implementation is one block, the
// whole box and grid, with no neighbours.
#pragma once

#include <array>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed {

// Cells [lo, hi) along each axis of the gas grid.
struct CellBlock {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  [[nodiscard]] long long count() const {
    return static_cast<long long>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
  [[nodiscard]] bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
};

// The box [lo, hi) of the particle domain a block covers; the domain's upper faces belong to
// the blocks that touch them, so that every point of the closed domain has one owner.
struct SpatialBlock {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::array<bool, 3> at_upper_face{true, true, true};
  [[nodiscard]] bool contains(const Vec3& x) const;
};

class Decomposition {
 public:
  // One process owning everything, the domain unstated (empty blocks).
  Decomposition() = default;
  // One block: the whole domain [domain_lo, domain_hi] and all `cells` of the gas grid.
  static Decomposition whole(const Vec3& domain_lo, const Vec3& domain_hi,
                             const std::array<int, 3>& cells, double ghost_width);

  // The blocks of a saved decomposition (a checkpoint), one CellBlock per rank, rank order.
  static Decomposition from_cell_blocks(const Vec3& domain_lo, const Vec3& domain_hi,
                                        const std::array<int, 3>& cells, double ghost_width,
                                        std::vector<CellBlock> blocks, int rank);
  [[nodiscard]] const std::vector<CellBlock>& cell_blocks() const { return cell_blocks_; }
  [[nodiscard]] SpatialBlock block_of(int r) const;
  // Whether x lies within the ghost width of rank r's block.
  [[nodiscard]] bool within_ghost_width_of(int r, const Vec3& x) const;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int ranks() const { return ranks_; }
  [[nodiscard]] const SpatialBlock& owned_block() const { return block_; }
  [[nodiscard]] const CellBlock& owned_cells() const { return cells_; }
  [[nodiscard]] const std::array<int, 3>& grid_cells() const { return grid_cells_; }
  // Ranks of the blocks that share a face, an edge or a corner with this one.
  [[nodiscard]] const std::vector<int>& neighbours() const { return neighbours_; }
  [[nodiscard]] double ghost_width() const { return ghost_width_; }

  // Whether a rod centred at x belongs to this process (a rod outside the domain belongs to the
  // block nearest to it, so that none is lost).
  [[nodiscard]] bool owns(const Vec3& x) const;
  // The rank owning a rod centred at x.
  [[nodiscard]] int owner_of(const Vec3& x) const;

 private:
  int rank_ = 0, ranks_ = 1;
  SpatialBlock block_;
  CellBlock cells_;
  std::array<int, 3> grid_cells_{0, 0, 0};
  std::vector<int> neighbours_;
  std::vector<CellBlock> cell_blocks_;
  Vec3 domain_lo_ = Vec3::Zero(), domain_hi_ = Vec3::Zero();
  double ghost_width_ = 0;
};

}  // namespace rodbed
