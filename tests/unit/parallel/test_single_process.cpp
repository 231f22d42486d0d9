// The parallel layer's promises, checked on its one-process implementation: one block owns the
// whole closed domain and every gas cell, with no neighbours; blocks that share a cut split the
// points on it so that each has exactly one owner (the rule the cuts between processes use);
// reductions of one process return their argument; the halo leaves owned data alone and has no
// ghosts to fill.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rodbed/core/error.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/parallel/halo.hpp"

namespace rodbed {
namespace {

const Vec3 kLo(0, 0, 0), kHi(0.1, 0.014, 1.0);
const std::array<int, 3> kCells{12, 3, 120};

TEST(SingleProcess, OneBlockOwnsTheClosedDomainAndEveryCell) {
  const Decomposition d = Decomposition::whole(kLo, kHi, kCells, 6.5e-3);
  EXPECT_EQ(d.rank(), 0);
  EXPECT_EQ(d.ranks(), 1);
  EXPECT_TRUE(d.neighbours().empty());
  EXPECT_DOUBLE_EQ(d.ghost_width(), 6.5e-3);
  EXPECT_EQ(d.owned_cells().count(), 12LL * 3 * 120);
  long long inside = 0;
  for (int k = -1; k <= 120; ++k)
    for (int j = -1; j <= 3; ++j)
      for (int i = -1; i <= 12; ++i) inside += d.owned_cells().contains(i, j, k) ? 1 : 0;
  EXPECT_EQ(inside, d.owned_cells().count());
  // Corners, faces and the upper faces themselves are inside the owned block.
  for (const Vec3& x : {kLo, kHi, Vec3(0.05, 0.014, 0.5), Vec3(0.1, 0.0, 1.0)})
    EXPECT_TRUE(d.owned_block().contains(x)) << x.transpose();
  EXPECT_FALSE(d.owned_block().contains(Vec3(0.05, 0.007, 1.0 + 1e-12)));
  // A rod that left the domain still has an owner (it is never lost).
  EXPECT_TRUE(d.owns(Vec3(0.05, 0.007, 1.5)));
  EXPECT_EQ(d.owner_of(Vec3(-1, -1, -1)), 0);
}

TEST(SingleProcess, PointsOnACutBelongToExactlyOneBlock) {
  // Two blocks split at z = 0.3 (a gas-cell face): the lower one's upper face is a cut.
  SpatialBlock lower, upper;
  lower.lo = kLo;
  lower.hi = Vec3(kHi.x(), kHi.y(), 0.3);
  lower.at_upper_face = {true, true, false};
  upper.lo = Vec3(0, 0, 0.3);
  upper.hi = kHi;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 10000; ++n) {
    Vec3 x(u(rng) * kHi.x(), u(rng) * kHi.y(), u(rng) * kHi.z());
    if (n % 3 == 0) x.z() = 0.3;      // on the cut
    if (n % 7 == 0) x.x() = kHi.x();  // on the domain's upper face
    EXPECT_EQ(int(lower.contains(x)) + int(upper.contains(x)), 1) << x.transpose();
  }
}

TEST(SingleProcess, BadDomainsAndGridsNameTheirKey) {
  try {
    (void)Decomposition::whole(kLo, Vec3(0.1, 0.0, 1.0), kCells, 0);
    FAIL() << "a flat domain was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("domain.size"), std::string::npos) << e.what();
  }
  try {
    (void)Decomposition::whole(kLo, kHi, {12, 0, 120}, 0);
    FAIL() << "a grid without cells was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gas.cells"), std::string::npos) << e.what();
  }
}

TEST(SingleProcess, ReductionsOfOneProcessReturnTheirArgument) {
  const Communicator c = Communicator::single();
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  EXPECT_TRUE(c.is_root());
  const double x = 0.1 + 0.2;  // not exactly representable: a sum must not round it again
  EXPECT_EQ(c.sum(x), x);
  EXPECT_EQ(c.max(-3.5), -3.5);
  EXPECT_EQ(c.min(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(c.sum(std::nan(""))));  // a NaN is never hidden
  EXPECT_EQ(c.sum(std::size_t{123456789}), std::size_t{123456789});
  EXPECT_EQ(c.sum(Vec3(1, -2, 3e-300)), Vec3(1, -2, 3e-300));
  EXPECT_EQ((c.sum(std::array<double, 3>{1.5, -0.0, 7})), (std::array<double, 3>{1.5, -0.0, 7}));
  std::vector<double> profile{0.1, 0.2, 0.3};
  c.sum_in_place(profile);
  EXPECT_EQ(profile, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(c.first_message(std::string("rod 7 left the domain")), "rod 7 left the domain");
  EXPECT_FALSE(c.first_message(std::nullopt).has_value());
  EXPECT_TRUE(c.any(true));
  EXPECT_FALSE(c.any(false));
  EXPECT_TRUE(c.all(true));
  EXPECT_FALSE(c.all(false));
}

TEST(SingleProcess, HaloLeavesOwnedDataAndClearsNothingElse) {
  const Halo h(Decomposition::whole(kLo, kHi, kCells, 1e-3), Communicator::single());
  std::vector<Vec3> forces{Vec3(1, 2, 3), Vec3(-1, 0, 0.5)};
  h.reverse_sum_rods(forces, forces.size());
  EXPECT_EQ(forces[0], Vec3(1, 2, 3));
  EXPECT_EQ(forces[1], Vec3(-1, 0, 0.5));
  // A value past the owned rods is a ghost's: after the reverse sum it holds nothing.
  std::vector<Vec3> with_ghost{Vec3(1, 1, 1), Vec3(2, 2, 2)};
  h.reverse_sum_rods(with_ghost, 1);
  EXPECT_EQ(with_ghost[0], Vec3(1, 1, 1));
  EXPECT_EQ(with_ghost[1], Vec3::Zero());
  std::vector<double> cells(static_cast<std::size_t>(h.decomposition().owned_cells().count()));
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = 1e-3 * double(c);
  const std::vector<double> before = cells;
  h.reverse_sum_cells(cells);
  h.exchange_ghost_cells(cells);
  EXPECT_EQ(cells, before);
}

}  // namespace
}  // namespace rodbed
