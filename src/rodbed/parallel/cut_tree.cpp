#include "rodbed/parallel/cut_tree.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

std::string describe(const CellBlock& b) {
  return fmt::format("[{}, {}) x [{}, {}) x [{}, {})", b.lo[0], b.hi[0], b.lo[1], b.hi[1], b.lo[2],
                     b.hi[2]);
}

[[noreturn]] void not_a_tiling(const std::string& why) {
  throw InputError("", "cell_blocks", "the blocks do not tile the gas grid: " + why);
}

// Builds the subtree of `box`, whose blocks are `ranks`, under a cut across the whole box.
class TreeOfBlocks {
 public:
  explicit TreeOfBlocks(CutTree& tree) : tree_(tree) {}

  int build(const CellBlock& box, std::vector<int> ranks) {
    const int node = static_cast<int>(tree_.nodes.size());
    tree_.nodes.emplace_back();
    if (ranks.size() == 1) {
      const CellBlock& b = tree_.blocks[static_cast<std::size_t>(ranks[0])];
      if (!(b == box))
        not_a_tiling(fmt::format("cells {} of the grid are in no block (rank {} has {})",
                                 describe(box), ranks[0], describe(b)));
      tree_.nodes[static_cast<std::size_t>(node)].rank = ranks[0];
      return node;
    }
    for (int a = 0; a < 3; ++a) {
      const auto axis = static_cast<std::size_t>(a);
      const auto block = [&](int r) -> const CellBlock& {
        return tree_.blocks[static_cast<std::size_t>(r)];
      };
      // In order of their lower faces, the first blocks form a side of a cut when none of them
      // reaches past the lower face of the next.
      std::stable_sort(ranks.begin(), ranks.end(),
                       [&](int p, int q) { return block(p).lo[axis] < block(q).lo[axis]; });
      int reach = box.lo[axis];
      for (std::size_t t = 1; t < ranks.size(); ++t) {
        reach = std::max(reach, block(ranks[t - 1]).hi[axis]);
        const int cut = block(ranks[t]).lo[axis];
        if (reach > cut) continue;
        CellBlock lower = box, upper = box;
        lower.hi[axis] = cut;
        upper.lo[axis] = cut;
        const std::vector<int> below(ranks.begin(), ranks.begin() + static_cast<long>(t));
        const std::vector<int> above(ranks.begin() + static_cast<long>(t), ranks.end());
        const int lo_node = build(lower, below);
        const int hi_node = build(upper, above);
        return tree_.join(node, a, cut, lo_node, hi_node);
      }
    }
    not_a_tiling(
        fmt::format("the blocks of ranks in cells {} overlap, or no cut across the whole "
                    "box separates them (only tilings made by cuts, as bisection and "
                    "slabs make, can be read)",
                    describe(box)));
  }

 private:
  CutTree& tree_;
};

}  // namespace

void CutTree::place(const CellGrid& grid) {
  for (Node& n : nodes)
    if (n.axis >= 0) n.at = grid.face(n.axis, n.cut);
}

CutTree CutTree::single(const std::array<int, 3>& cells) {
  CutTree t;
  t.nodes.push_back(Node{-1, 0, 0, -1, -1, 0});
  t.blocks.push_back(CellBlock{{0, 0, 0}, cells});
  return t;
}

CutTree CutTree::of_blocks(const std::array<int, 3>& cells, std::vector<CellBlock> blocks) {
  if (blocks.empty()) throw InputError("", "cell_blocks", "no blocks: at least one rank needs one");
  const CellBlock grid{{0, 0, 0}, cells};
  long long covered = 0;
  for (std::size_t r = 0; r < blocks.size(); ++r) {
    const CellBlock& b = blocks[r];
    for (std::size_t a = 0; a < 3; ++a)
      if (b.lo[a] < 0 || b.hi[a] > cells[a] || b.lo[a] >= b.hi[a])
        not_a_tiling(fmt::format("rank {} has cells {}, empty or outside the grid's {}", r,
                                 describe(b), describe(grid)));
    covered += b.count();
  }
  if (covered != grid.count())
    not_a_tiling(fmt::format("the blocks hold {} cells between them, the grid has {}", covered,
                             grid.count()));
  CutTree t;
  t.blocks = std::move(blocks);
  std::vector<int> ranks(t.blocks.size());
  for (std::size_t r = 0; r < ranks.size(); ++r) ranks[r] = static_cast<int>(r);
  TreeOfBlocks(t).build(grid, std::move(ranks));
  return t;
}

}  // namespace rodbed
