// Which part of the bed each process owns: a block of the particle domain whose faces lie on
// gas-cell faces, so that the gas cells of the block are exactly the cells it owns; its
// neighbours; and the ghost width (the longest rod plus the neighbour-list skin), within which
// rods and cells of a neighbour are copied here as ghosts. The blocks come from recursive
// coordinate bisection of the gas grid by cost (bisection.hpp, docs/parallel.md), from equal
// slabs along z (for comparison), or from a saved decomposition; every rank holds all blocks and
// the tree of cuts, so that it can name the owner of any point.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/parallel/block.hpp"
#include "rodbed/parallel/cell_grid.hpp"
#include "rodbed/parallel/cut_tree.hpp"

namespace rodbed {

// Cost weights of a cell's content for balancing (cost units per DEM step), and how the cuts
// run: columns_first cuts across x and y before z, so that every block is a column of the whole
// height where the grid allows, and a layered bed (dense below, freeboard above) gives each block
// its share of the rods and of the gas cells alike (a run whose gas grid is cut along the blocks
// steps both, one after the other).
struct CostWeights {
  double rod = 1, contact = 1, cell = 0;
  bool columns_first = false;
};

class Decomposition {
 public:
  // One process owning everything, the domain unstated (empty blocks).
  Decomposition();
  // One block: the whole domain [domain_lo, domain_hi] and all `cells` of the gas grid.
  static Decomposition whole(const Vec3& domain_lo, const Vec3& domain_hi,
                             const std::array<int, 3>& cells, double ghost_width);
  // Recursive coordinate bisection by `cell_cost`, one value per gas cell, cell (i, j, k) at
  // (k * ny + j) * nx + i (nx = cells[0], ny = cells[1]); this process is `rank` of `ranks`.
  // Throws InputError (key ranks) when the grid has no room for `ranks` blocks at least the
  // ghost width thick, and for costs of the wrong count, negative or not finite.
  static Decomposition bisection(const Vec3& domain_lo, const Vec3& domain_hi,
                                 const std::array<int, 3>& cells, double ghost_width, int ranks,
                                 int rank, std::span<const double> cell_cost,
                                 bool columns_first = false);
  // Equal slabs along z (the naive cut), each at least the ghost width thick.
  static Decomposition slabs(const Vec3& domain_lo, const Vec3& domain_hi,
                             const std::array<int, 3>& cells, double ghost_width, int ranks,
                             int rank);
  // The blocks of a saved decomposition (a checkpoint), one CellBlock per rank, rank order. They
  // must tile the grid as cuts across whole boxes do (bisection and slabs make such tilings).
  static Decomposition from_cell_blocks(const Vec3& domain_lo, const Vec3& domain_hi,
                                        const std::array<int, 3>& cells, double ghost_width,
                                        std::vector<CellBlock> blocks, int rank);

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int ranks() const { return static_cast<int>(tree_.blocks.size()); }
  [[nodiscard]] const SpatialBlock& owned_block() const { return block_; }
  [[nodiscard]] const CellBlock& owned_cells() const { return cells_; }
  [[nodiscard]] const std::array<int, 3>& grid_cells() const { return grid_.cells; }
  [[nodiscard]] const CellGrid& cell_grid() const { return grid_; }
  [[nodiscard]] const Vec3& domain_lo() const { return grid_.lo; }
  [[nodiscard]] const Vec3& domain_hi() const { return grid_.hi; }
  // Ranks other than this one whose block lies within the ghost width of this block (box to box
  // distance, so face, edge and corner neighbours), ascending.
  [[nodiscard]] const std::vector<int>& neighbours() const { return neighbours_; }
  [[nodiscard]] double ghost_width() const { return ghost_width_; }
  // Every rank's block of cells, rank order.
  [[nodiscard]] const std::vector<CellBlock>& cell_blocks() const { return tree_.blocks; }
  // Rank r's box.
  [[nodiscard]] SpatialBlock block_of(int r) const;

  // Whether a rod centred at x belongs to this process (a rod outside the domain belongs to the
  // block of the point clamped into the domain, so that none is lost).
  [[nodiscard]] bool owns(const Vec3& x) const { return owner_of(x) == rank_; }
  // The rank owning a rod centred at x: a walk down the tree of cuts (log2 ranks comparisons).
  [[nodiscard]] int owner_of(const Vec3& x) const { return tree_.rank_at(x); }
  // Whether x lies within the ghost width of rank r's block (distance from x to its box <=
  // width).
  [[nodiscard]] bool within_ghost_width_of(int r, const Vec3& x) const;

  // max / mean of per-rank costs (1 = perfect balance; 1 when every cost is 0).
  [[nodiscard]] static double imbalance(std::span<const double> cost_per_rank);
  // Cost of each rank's block from a cell cost array (indexed as for bisection).
  [[nodiscard]] std::vector<double> block_costs(std::span<const double> cell_cost) const;

 private:
  static Decomposition assemble(const CellGrid& grid, double ghost_width, CutTree tree, int rank);

  int rank_ = 0;
  CellGrid grid_;
  double ghost_width_ = 0;
  CutTree tree_;
  SpatialBlock block_;
  CellBlock cells_;
  std::vector<int> neighbours_;
};

}  // namespace rodbed
