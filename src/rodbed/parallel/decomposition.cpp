#include "rodbed/parallel/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/parallel/bisection.hpp"

namespace rodbed {
namespace {

CellGrid checked_grid(const Vec3& domain_lo, const Vec3& domain_hi, const std::array<int, 3>& cells,
                      double ghost_width) {
  for (int a = 0; a < 3; ++a) {
    if (!(domain_hi[a] > domain_lo[a]))
      throw InputError("", "domain.size", "the domain must have a positive extent on every axis");
    if (cells[static_cast<std::size_t>(a)] < 1)
      throw InputError("", "gas.cells", "every axis needs at least one gas cell");
  }
  if (!(ghost_width >= 0) || !std::isfinite(ghost_width))
    throw InputError("", "ghost width", "must be >= 0 (the longest rod plus the skin)");
  return CellGrid{domain_lo, domain_hi, cells};
}

void check_ranks(int ranks, int rank) {
  if (ranks < 1)
    throw InputError("(command line)", "ranks",
                     fmt::format("{} ranks: at least 1 is needed", ranks));
  if (rank < 0 || rank >= ranks)
    throw InputError("", "rank",
                     fmt::format("rank {} of {}: must be in [0, {})", rank, ranks, ranks));
}

void check_costs(const CellGrid& grid, std::span<const double> cell_cost) {
  if (cell_cost.size() != grid.cell_count())
    throw InputError(
        "", "cell_cost",
        fmt::format("{} values for a grid of {} x {} x {} = {} cells", cell_cost.size(),
                    grid.cells[0], grid.cells[1], grid.cells[2], grid.cell_count()));
  for (std::size_t c = 0; c < cell_cost.size(); ++c)
    if (!(cell_cost[c] >= 0) || !std::isfinite(cell_cost[c]))
      throw InputError(
          "", "cell_cost",
          fmt::format("cell {} costs {}: every cost must be finite and >= 0", c, cell_cost[c]));
}

double squared(double x) {
  return x * x;
}

// Squared distance between two boxes (0 when they touch or overlap).
double box_distance_squared(const SpatialBlock& a, const SpatialBlock& b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += squared(std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]}));
  return d2;
}

}  // namespace

Decomposition::Decomposition() : tree_(CutTree::single({0, 0, 0})) {}

Decomposition Decomposition::assemble(const CellGrid& grid, double ghost_width, CutTree tree,
                                      int rank) {
  check_ranks(static_cast<int>(tree.blocks.size()), rank);
  Decomposition d;
  d.rank_ = rank;
  d.grid_ = grid;
  d.ghost_width_ = ghost_width;
  d.tree_ = std::move(tree);
  d.tree_.place(grid);
  d.cells_ = d.tree_.blocks[static_cast<std::size_t>(rank)];
  d.block_ = d.block_of(rank);
  const double reach2 = squared(ghost_width);
  for (int s = 0; s < d.ranks(); ++s)
    if (s != rank && box_distance_squared(d.block_, d.block_of(s)) <= reach2)
      d.neighbours_.push_back(s);
  return d;
}

Decomposition Decomposition::whole(const Vec3& domain_lo, const Vec3& domain_hi,
                                   const std::array<int, 3>& cells, double ghost_width) {
  const CellGrid grid = checked_grid(domain_lo, domain_hi, cells, ghost_width);
  return assemble(grid, ghost_width, CutTree::single(cells), 0);
}

Decomposition Decomposition::bisection(const Vec3& domain_lo, const Vec3& domain_hi,
                                       const std::array<int, 3>& cells, double ghost_width,
                                       int ranks, int rank, std::span<const double> cell_cost,
                                       bool columns_first) {
  const CellGrid grid = checked_grid(domain_lo, domain_hi, cells, ghost_width);
  check_ranks(ranks, rank);
  check_costs(grid, cell_cost);
  return assemble(grid, ghost_width,
                  bisect_by_cost(grid, ghost_width, ranks, cell_cost, columns_first), rank);
}

Decomposition Decomposition::slabs(const Vec3& domain_lo, const Vec3& domain_hi,
                                   const std::array<int, 3>& cells, double ghost_width, int ranks,
                                   int rank) {
  const CellGrid grid = checked_grid(domain_lo, domain_hi, cells, ghost_width);
  check_ranks(ranks, rank);
  return assemble(grid, ghost_width, equal_slabs_along_z(grid, ghost_width, ranks), rank);
}

Decomposition Decomposition::from_cell_blocks(const Vec3& domain_lo, const Vec3& domain_hi,
                                              const std::array<int, 3>& cells, double ghost_width,
                                              std::vector<CellBlock> blocks, int rank) {
  const CellGrid grid = checked_grid(domain_lo, domain_hi, cells, ghost_width);
  return assemble(grid, ghost_width, CutTree::of_blocks(cells, std::move(blocks)), rank);
}

SpatialBlock Decomposition::block_of(int r) const {
  check_ranks(ranks(), r);
  const CellBlock& c = tree_.blocks[static_cast<std::size_t>(r)];
  SpatialBlock b;
  for (int a = 0; a < 3; ++a) {
    const auto axis = static_cast<std::size_t>(a);
    b.lo[a] = grid_.face(a, c.lo[axis]);
    b.hi[a] = grid_.face(a, c.hi[axis]);
    b.at_upper_face[axis] = c.hi[axis] >= grid_.cells[axis];
  }
  return b;
}

bool Decomposition::within_ghost_width_of(int r, const Vec3& x) const {
  const SpatialBlock b = block_of(r);
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += squared(std::max({0.0, b.lo[k] - x[k], x[k] - b.hi[k]}));
  return d2 <= squared(ghost_width_);
}

double Decomposition::imbalance(std::span<const double> cost_per_rank) {
  if (cost_per_rank.empty()) return 1;
  double sum = 0, most = 0;
  for (const double c : cost_per_rank) {
    sum += c;
    most = std::max(most, c);
  }
  const double mean = sum / static_cast<double>(cost_per_rank.size());
  return mean > 0 ? most / mean : 1;
}

std::vector<double> Decomposition::block_costs(std::span<const double> cell_cost) const {
  check_costs(grid_, cell_cost);
  std::vector<double> cost(tree_.blocks.size(), 0.0);
  for (std::size_t r = 0; r < cost.size(); ++r) {
    const CellBlock& b = tree_.blocks[r];
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) cost[r] += cell_cost[grid_.flat_index(i, j, k)];
  }
  return cost;
}

}  // namespace rodbed
