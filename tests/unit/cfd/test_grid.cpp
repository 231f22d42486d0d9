// Grid::nearest_cell against an independent search: the cell whose box [i h, (i + 1) h) holds the
// point, for random points away from the faces (within 1e-9 relative of a face either cell is
// right: the multiplication by 1 / h and the box bounds i h round differently there); points on
// the far boundary in the last cell; points outside in the nearest cell; on a cut grid the
// nearest stored cell.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodbed/cfd/grid.hpp"

namespace rodbed {
namespace {

// The index of the box along one axis that holds x, by testing every box; -1 if none or if x lies
// within TOL of a face.
int box_holding(double x, double h, int n, double tol) {
  for (int i = 0; i < n; ++i) {
    const double lo = i * h, hi = (i + 1) * h;
    if (std::abs(x - lo) < tol || std::abs(x - hi) < tol) return -1;
    if (x > lo && x < hi) return i;
  }
  return -1;
}

TEST(Grid, NearestCellIsTheBoxThatHoldsThePoint) {
  const Grid g({12, 3, 120}, Vec3(0.1, 0.014, 1.0));
  const Vec3 h = g.spacing();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int t = 0; t < 20000; ++t) {
    const Vec3 x(unit(rng) * g.length[0], unit(rng) * g.length[1], unit(rng) * g.length[2]);
    std::array<int, 3> c{};
    bool clear = true;
    for (std::size_t d = 0; d < 3; ++d) {
      const auto e = static_cast<Eigen::Index>(d);
      c[d] = box_holding(x[e], h[e], g.n[d], 1e-9 * g.length[e]);
      clear = clear && c[d] >= 0;
    }
    if (!clear) continue;
    ++checked;
    ASSERT_EQ(g.nearest_cell(x), g.index(c[0], c[1], c[2])) << x.transpose();
  }
  EXPECT_GT(checked, 19000);
}

TEST(Grid, PointsOnTheFarBoundaryOrOutsideGoToTheNearestCell) {
  const Grid g({12, 3, 120}, Vec3(0.1, 0.014, 1.0));
  EXPECT_EQ(g.nearest_cell(g.length), g.index(11, 2, 119));
  EXPECT_EQ(g.nearest_cell(Vec3::Zero()), g.index(0, 0, 0));
  EXPECT_EQ(g.nearest_cell(Vec3(-0.5, 0.007, 2.0)), g.index(0, 1, 119));
  EXPECT_EQ(g.nearest_cell(Vec3(0.2, -1e300, 0.5)), g.index(11, 0, 60));
}

TEST(Grid, OnACutGridTheNearestStoredCell) {
  Grid g({12, 3, 120}, Vec3(0.1, 0.014, 1.0));
  g.owned = CellBlock{{0, 0, 40}, {12, 3, 80}};
  g.stored = CellBlock{{0, 0, 39}, {12, 3, 81}};
  const Vec3 h = g.spacing();
  EXPECT_EQ(g.nearest_cell(Vec3(0.5 * h[0], 0.5 * h[1], 60.5 * h[2])), g.index(0, 0, 60));
  EXPECT_EQ(g.nearest_cell(Vec3(0.5 * h[0], 0.5 * h[1], 10.5 * h[2])), g.index(0, 0, 39));
  EXPECT_EQ(g.nearest_cell(Vec3(0.5 * h[0], 0.5 * h[1], 100.5 * h[2])), g.index(0, 0, 80));
}

}  // namespace
}  // namespace rodbed
