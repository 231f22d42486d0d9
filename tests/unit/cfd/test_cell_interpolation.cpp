// Trilinear interpolation of cell-centred values (cell_interpolation.hpp): a linear field is
// reproduced exactly between the cell centres, on the whole grid and on a stored block that
// does not start at cell 0 (a cut grid's ghosted block), and held constant beyond the outer
// centres.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rodbed/cfd/cell_interpolation.hpp"
#include "rodbed/cfd/grid.hpp"

namespace rodbed {
namespace {

double linear(const Vec3& x) {
  return 0.3 + 2.0 * x.x() - 7.0 * x.y() + 5.0 * x.z();
}

// The field's values at the stored cells' centres.
std::vector<double> centre_values(const Grid& g) {
  std::vector<double> v(g.cells());
  for (std::size_t c = 0; c < g.cells(); ++c) {
    const auto [i, j, k] = g.stored_cell(c);
    v[c] = linear(g.cell_centre(i, j, k));
  }
  return v;
}

TEST(CellInterpolation, LinearFieldsBetweenTheCentresOfAnyStoredBlock) {
  Grid cut({12, 3, 10}, Vec3(0.12, 0.015, 0.1));
  cut.stored = CellBlock{{3, 0, 2}, {10, 3, 9}};
  std::mt19937_64 rng(9);
  for (const Grid& g : {Grid({12, 3, 10}, Vec3(0.12, 0.015, 0.1)), cut}) {
    const std::vector<double> values = centre_values(g);
    const CellInterpolation at(g);
    const auto get = [&](std::size_t c) { return values[c]; };
    const Vec3 h = g.spacing();
    // between the centres of the stored block's cells
    std::array<std::uniform_real_distribution<double>, 3> u;
    for (std::size_t d = 0; d < 3; ++d)
      u[d] = std::uniform_real_distribution<double>((g.stored.lo[d] + 0.5) * h[d],
                                                    (g.stored.hi[d] - 0.5) * h[d]);
    for (int trial = 0; trial < 500; ++trial) {
      const Vec3 x(u[0](rng), u[1](rng), u[2](rng));
      EXPECT_NEAR(at.at(x, get), linear(x), 1e-12) << x.transpose();
    }
  }
}

TEST(CellInterpolation, ConstantBeyondTheOuterCentres) {
  const Grid g({12, 3, 10}, Vec3(0.12, 0.015, 0.1));
  const std::vector<double> values = centre_values(g);
  const CellInterpolation at(g);
  const auto get = [&](std::size_t c) { return values[c]; };
  const Vec3 h = g.spacing();
  // below the first centre in x and beyond the box in z: the value at the clamped point
  const Vec3 outside(0.2 * h.x(), 0.007, 0.1 + 0.03);
  const Vec3 clamped(0.5 * h.x(), 0.007, 0.1 - 0.5 * h.z());
  EXPECT_NEAR(at.at(outside, get), linear(clamped), 1e-12);
  // a single cell across y: the value of its centre at any y
  const Grid flat({12, 1, 10}, Vec3(0.12, 0.015, 0.1));
  const std::vector<double> flat_values = centre_values(flat);
  const CellInterpolation flat_at(flat);
  const auto flat_get = [&](std::size_t c) { return flat_values[c]; };
  for (const double y : {0.0, 0.004, 0.015})
    EXPECT_NEAR(flat_at.at(Vec3(0.05, y, 0.05), flat_get), linear(Vec3(0.05, 0.0075, 0.05)), 1e-12);
}

}  // namespace
}  // namespace rodbed
