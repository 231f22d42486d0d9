#include "rodbed/parallel/bisection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/parallel/bisection_capacity.hpp"

namespace rodbed {
namespace {

// Extents this close (relative) count as equal; then x goes before y before z.
constexpr double kSameExtent = 1e-9;

class Bisector {
 public:
  Bisector(const CellGrid& grid, std::span<const double> cost, BisectionCapacity& capacity,
           CutTree& tree, bool columns_first)
      : grid_(grid), cost_(cost), capacity_(capacity), tree_(tree), columns_first_(columns_first) {}

  // Builds the subtree that gives `box` to ranks [first, first + ranks); returns its node.
  int build(const CellBlock& box, int first, int ranks) {
    const int node = static_cast<int>(tree_.nodes.size());
    tree_.nodes.emplace_back();
    if (ranks == 1) {
      tree_.nodes[static_cast<std::size_t>(node)].rank = first;
      tree_.blocks[static_cast<std::size_t>(first)] = box;
      return node;
    }
    const int lower_ranks = ranks / 2, upper_ranks = ranks - lower_ranks;
    const Units u = capacity_.units(lengths(box));
    for (const int a : axes_by_cost_extent(box)) {
      const auto axis = static_cast<std::size_t>(a);
      const long long m = u[axis];
      if (m < 2) continue;
      const long long lower_units = capacity_.fewest_units(a, u, lower_ranks, m - 1);
      if (lower_units > m - 1) continue;
      const long long upper_units = capacity_.fewest_units(a, u, upper_ranks, m - lower_units);
      if (upper_units > m - lower_units) continue;
      const int thinnest = capacity_.thinnest()[axis];
      const int lowest = box.lo[axis] + static_cast<int>(lower_units) * thinnest;
      const int highest = box.hi[axis] - static_cast<int>(upper_units) * thinnest;
      const int cut = balanced_cut(box, a, lowest, highest, lower_ranks, ranks);
      CellBlock lower = box, upper = box;
      lower.hi[axis] = cut;
      upper.lo[axis] = cut;
      const int lo_node = build(lower, first, lower_ranks);
      const int hi_node = build(upper, first + lower_ranks, upper_ranks);
      return tree_.join(node, a, cut, lo_node, hi_node);
    }
    // The root's capacity was checked, and every cut keeps room for both sides' ranks.
    throw std::logic_error("bisection: a box that fits its ranks has no cut");
  }

 private:
  static std::array<int, 3> lengths(const CellBlock& b) {
    return {b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
  }

  [[nodiscard]] double cost(int i, int j, int k) const { return cost_[grid_.flat_index(i, j, k)]; }

  template <class Visit>
  void for_each_cell(const CellBlock& b, Visit&& visit) const {
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) visit(i, j, k);
  }

  // The axes, longest first, of the box around the cells that cost more than the cheapest cell
  // of `box` (an empty cell's cost): where the rods are, not where the walls are. A box of equal
  // cells is measured whole.
  [[nodiscard]] std::array<int, 3> axes_by_cost_extent(const CellBlock& box) const {
    double cheapest = std::numeric_limits<double>::infinity();
    for_each_cell(box, [&](int i, int j, int k) { cheapest = std::min(cheapest, cost(i, j, k)); });
    CellBlock costly{box.hi, box.lo};
    for_each_cell(box, [&](int i, int j, int k) {
      if (!(cost(i, j, k) > cheapest)) return;
      const std::array<int, 3> c{i, j, k};
      for (std::size_t a = 0; a < 3; ++a) {
        costly.lo[a] = std::min(costly.lo[a], c[a]);
        costly.hi[a] = std::max(costly.hi[a], c[a] + 1);
      }
    });
    if (costly.lo[0] >= costly.hi[0]) costly = box;
    std::array<double, 3> extent{};
    for (int a = 0; a < 3; ++a) {
      const auto axis = static_cast<std::size_t>(a);
      extent[axis] = (costly.hi[axis] - costly.lo[axis]) * grid_.cell_size(a);
    }
    std::array<int, 3> order{0, 1, 2};
    std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
      if (columns_first_ && (p == 2) != (q == 2)) return q == 2;  // z after x and y
      return extent[static_cast<std::size_t>(p)] >
             extent[static_cast<std::size_t>(q)] * (1 + kSameExtent);
    });
    return order;
  }

  // The cut in [lowest, highest] whose lower side's cost is nearest to its share; among equal
  // costs (an empty region) the one nearest to the share of cells, then the lowest.
  [[nodiscard]] int balanced_cut(const CellBlock& box, int a, int lowest, int highest,
                                 int lower_ranks, int ranks) const {
    const auto axis = static_cast<std::size_t>(a);
    const int first = box.lo[axis], length = box.hi[axis] - first;
    std::vector<double> layer(static_cast<std::size_t>(length), 0.0);
    for_each_cell(box, [&](int i, int j, int k) {
      const std::array<int, 3> c{i, j, k};
      layer[static_cast<std::size_t>(c[axis] - first)] += cost(i, j, k);
    });
    std::vector<double> below(layer.size() + 1, 0.0);  // cost of layers [first, first + t)
    for (std::size_t t = 0; t < layer.size(); ++t) below[t + 1] = below[t] + layer[t];
    const double share = below.back() * lower_ranks / ranks;
    int best = lowest;
    double best_miss = std::numeric_limits<double>::infinity();
    long long best_cells_miss = 0;
    for (int c = lowest; c <= highest; ++c) {
      const double miss = std::abs(below[static_cast<std::size_t>(c - first)] - share);
      const long long cells_miss = std::llabs(static_cast<long long>(c - first) * ranks -
                                              static_cast<long long>(length) * lower_ranks);
      if (miss < best_miss || (miss == best_miss && cells_miss < best_cells_miss)) {
        best = c;
        best_miss = miss;
        best_cells_miss = cells_miss;
      }
    }
    return best;
  }

  const CellGrid& grid_;
  std::span<const double> cost_;
  BisectionCapacity& capacity_;
  CutTree& tree_;
  bool columns_first_ = false;
};

}  // namespace

CutTree bisect_by_cost(const CellGrid& grid, double ghost_width, int ranks,
                       std::span<const double> cell_cost, bool columns_first) {
  BisectionCapacity capacity(grid, ghost_width);
  if (!capacity.fits(capacity.units(grid.cells), ranks))
    throw InputError("(command line)", "ranks", capacity.refusal(ranks));
  CutTree tree;
  tree.blocks.resize(static_cast<std::size_t>(ranks));
  Bisector(grid, cell_cost, capacity, tree, columns_first)
      .build(CellBlock{{0, 0, 0}, grid.cells}, 0, ranks);
  return tree;
}

CutTree equal_slabs_along_z(const CellGrid& grid, double ghost_width, int ranks) {
  const int nz = grid.cells[2], thinnest = grid.cells_spanning(2, ghost_width);
  if (nz / ranks < thinnest)
    throw InputError(
        "(command line)", "ranks",
        fmt::format("{} ranks asked for, but the {} gas cells along z ({:.3g} mm) make at most {} "
                    "equal slabs at least the ghost width ({:.3g} mm) thick; use fewer ranks",
                    ranks, nz, 1e3 * grid.cell_size(2), std::max(1, nz / thinnest),
                    1e3 * ghost_width));
  // Slab r holds the cells [r nz / ranks, (r + 1) nz / ranks) along z.
  const auto face = [&](int r) { return static_cast<int>(static_cast<long long>(r) * nz / ranks); };
  CutTree tree;
  tree.blocks.resize(static_cast<std::size_t>(ranks));
  const auto build = [&](const auto& self, int first, int n) -> int {
    const int node = static_cast<int>(tree.nodes.size());
    tree.nodes.emplace_back();
    if (n == 1) {
      tree.nodes[static_cast<std::size_t>(node)].rank = first;
      tree.blocks[static_cast<std::size_t>(first)] =
          CellBlock{{0, 0, face(first)}, {grid.cells[0], grid.cells[1], face(first + 1)}};
      return node;
    }
    const int lower = n / 2;
    const int lo_node = self(self, first, lower);
    const int hi_node = self(self, first + lower, n - lower);
    CutTree::Node& cut = tree.nodes[static_cast<std::size_t>(node)];
    cut.axis = 2;
    cut.cut = face(first + lower);
    cut.lower = lo_node;
    cut.upper = hi_node;
    return node;
  };
  build(build, 0, ranks);
  return tree;
}

}  // namespace rodbed
