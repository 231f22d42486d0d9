// The tree of cuts that splits the gas grid into one block of cells per rank. An inner node cuts
// its box at a cell face along one axis; a leaf is one rank's block. Finding the owner of a point
// walks from the root, one comparison per level, instead of testing every block.
#pragma once

#include <array>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/parallel/block.hpp"
#include "rodbed/parallel/cell_grid.hpp"

namespace rodbed {

struct CutTree {
  struct Node {
    int axis = -1;  // -1: a leaf
    int cut = 0;    // cell index of the cut face: the lower side holds cells [.., cut)
    double at = 0;  // its coordinate, grid.face(axis, cut) (set by place)
    int lower = -1, upper = -1;
    int rank = -1;  // a leaf's rank
  };
  std::vector<Node> nodes;  // nodes[0] is the root
  // Makes NODE the cut at cell CUT along AXIS between two built subtrees; returns NODE.
  int join(int node, int axis, int cut, int lower, int upper) {
    Node& n = nodes[static_cast<std::size_t>(node)];
    n.axis = axis;
    n.cut = cut;
    n.lower = lower;
    n.upper = upper;
    return node;
  }
  std::vector<CellBlock> blocks;  // rank order

  // One rank owning the whole grid.
  static CutTree single(const std::array<int, 3>& cells);
  // The tree of a given tiling, for blocks that cuts across the whole box can separate (as
  // bisection and slabs make them). Throws InputError (key cell_blocks) for blocks that leave
  // the grid, are empty, overlap, leave cells uncovered or cannot be separated by such cuts.
  static CutTree of_blocks(const std::array<int, 3>& cells, std::vector<CellBlock> blocks);

  // Sets each cut's coordinate from the grid: the same numbers as the blocks' boxes.
  void place(const CellGrid& grid);
  // Rank of the block holding x: a point on a cut goes to the upper side, one outside the grid
  // to the block it would be in if clamped onto the grid (the comparisons do the clamping).
  [[nodiscard]] int rank_at(const Vec3& x) const {
    int n = 0;
    while (nodes[static_cast<std::size_t>(n)].axis >= 0) {
      const Node& c = nodes[static_cast<std::size_t>(n)];
      n = x[c.axis] >= c.at ? c.upper : c.lower;
    }
    return nodes[static_cast<std::size_t>(n)].rank;
  }
};

}  // namespace rodbed
