// CellGrid::nearest_cell: the flat index (k ny + j) nx + i of the cell holding a point, clamped
// to the grid for a point outside the box (the cost of a rod that has left it still counts).
#include <gtest/gtest.h>

#include "rodbed/parallel/cell_grid.hpp"

namespace rodbed {
namespace {

TEST(CellGrid, NearestCellHoldsThePointOrIsTheClosestOne) {
  const CellGrid g{Vec3(1.0, 2.0, 3.0), Vec3(2.0, 2.5, 4.0), {4, 2, 5}};  // cells 0.25 x 0.25 x 0.2
  EXPECT_EQ(g.nearest_cell(Vec3(1.01, 2.01, 3.01)), g.flat_index(0, 0, 0));
  EXPECT_EQ(g.nearest_cell(Vec3(1.6, 2.3, 3.5)), g.flat_index(2, 1, 2));
  EXPECT_EQ(g.nearest_cell(Vec3(1.99, 2.49, 3.99)), g.flat_index(3, 1, 4));
  EXPECT_EQ(g.nearest_cell(Vec3(0.0, 2.3, 9.0)), g.flat_index(0, 1, 4));  // outside: clamped
  EXPECT_EQ(g.nearest_cell(Vec3(2.0, 2.5, 4.0)), g.flat_index(3, 1, 4));  // the far corner
}

}  // namespace
}  // namespace rodbed
