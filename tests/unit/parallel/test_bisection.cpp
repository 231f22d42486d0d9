// Recursive coordinate bisection and the other ways of cutting the grid, checked in one process
// by building every rank's decomposition: the blocks tile the grid, every point has one owner,
// each cut balances the cost to within one slab of cells, neighbours and ghost reach agree with
// brute force, a settled tall bed is cut across its width, and saved blocks give the same owners.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rodbed/core/error.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {
namespace {

// A grid of 10 mm cells away from the origin; a ghost width of 15 mm needs two cells a side.
const Vec3 kLo(-0.05, 0.01, 0.2), kHi(0.15, 0.07, 0.6);
const std::array<int, 3> kCells{20, 6, 40};
constexpr double kGhost = 0.015;
constexpr std::size_t kCellCount = 20 * 6 * 40;

// The small bed: 0.1 x 0.014 x 1 m, 12 x 3 x 120 cells, rods of 6 mm and a 0.5 mm skin.
const Vec3 kBedHi(0.1, 0.014, 1.0);
const std::array<int, 3> kBedCells{12, 3, 120};
constexpr double kBedGhost = 6.5e-3;

std::size_t flat(const std::array<int, 3>& n, int i, int j, int k) {
  return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) +
          static_cast<std::size_t>(j)) *
             static_cast<std::size_t>(n[0]) +
         static_cast<std::size_t>(i);
}

// Costs uniform in [lo, hi), or mostly zero with a few heavy cells (a sparse bed).
std::vector<double> random_costs(std::size_t n, unsigned seed, bool sparse = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> c(n);
  for (double& x : c) x = sparse ? (u(rng) < 0.1 ? 10 * u(rng) : 0.0) : 0.5 + u(rng);
  return c;
}

std::vector<Decomposition> every_rank(int ranks, const std::vector<double>& cost) {
  std::vector<Decomposition> d;
  for (int r = 0; r < ranks; ++r)
    d.push_back(Decomposition::bisection(kLo, kHi, kCells, kGhost, ranks, r, cost));
  return d;
}

double distance_to_box(const SpatialBlock& b, const Vec3& x) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double gap = std::max({0.0, b.lo[a] - x[a], x[a] - b.hi[a]});
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

double box_distance(const SpatialBlock& p, const SpatialBlock& q) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double gap = std::max({0.0, q.lo[a] - p.hi[a], p.lo[a] - q.hi[a]});
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

double cost_of(const CellBlock& b, const std::array<int, 3>& n, const std::vector<double>& cost) {
  double s = 0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) s += cost[flat(n, i, j, k)];
  return s;
}

CellBlock bounding(const std::vector<CellBlock>& blocks, int first, int count) {
  CellBlock u = blocks[static_cast<std::size_t>(first)];
  for (int r = first; r < first + count; ++r)
    for (std::size_t a = 0; a < 3; ++a) {
      u.lo[a] = std::min(u.lo[a], blocks[static_cast<std::size_t>(r)].lo[a]);
      u.hi[a] = std::max(u.hi[a], blocks[static_cast<std::size_t>(r)].hi[a]);
    }
  return u;
}

// Points of every kind: inside, on the blocks' faces (the cuts and the domain's faces) and
// outside the domain.
std::vector<Vec3> probe_points(const Decomposition& d, unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points;
  const Vec3 size = kHi - kLo;
  for (int n = 0; n < count; ++n) {
    Vec3 x = kLo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(size);
    const int axis = n % 3;
    const SpatialBlock b = d.block_of(static_cast<int>(u(rng) * d.ranks()) % d.ranks());
    switch (n % 5) {
      case 1:
        x[axis] = b.lo[axis];
        break;  // on a cut or the domain's lower face
      case 2:
        x[axis] = b.hi[axis];
        break;  // on a cut or the domain's upper face
      case 3:
        x[axis] = (u(rng) < 0.5 ? kLo[axis] - u(rng) : kHi[axis] + u(rng));
        break;
      default:
        break;
    }
    points.push_back(x);
  }
  for (const Vec3& corner : {kLo, kHi, Vec3(kLo.x(), kHi.y(), kLo.z())}) points.push_back(corner);
  return points;
}

TEST(Bisection, BlocksTileTheGridForEveryRankCount) {
  for (int ranks = 1; ranks <= 17; ++ranks) {
    for (const bool sparse : {false, true}) {
      const auto cost = random_costs(kCellCount, 100U + static_cast<unsigned>(ranks), sparse);
      const auto d = every_rank(ranks, cost);
      const auto& blocks = d[0].cell_blocks();
      ASSERT_EQ(static_cast<int>(blocks.size()), ranks);
      std::vector<int> owners(kCellCount, 0);
      for (int r = 0; r < ranks; ++r) {
        // Every rank computes the same tree from the same costs.
        EXPECT_EQ(d[static_cast<std::size_t>(r)].cell_blocks(), blocks) << ranks << " ranks";
        EXPECT_EQ(d[static_cast<std::size_t>(r)].owned_cells(),
                  blocks[static_cast<std::size_t>(r)]);
        const CellBlock& b = blocks[static_cast<std::size_t>(r)];
        for (int k = b.lo[2]; k < b.hi[2]; ++k)
          for (int j = b.lo[1]; j < b.hi[1]; ++j)
            for (int i = b.lo[0]; i < b.hi[0]; ++i) ++owners[flat(kCells, i, j, k)];
        // No cut leaves a block thinner than the ghost width.
        const SpatialBlock s = d[0].block_of(r);
        for (int a = 0; a < 3; ++a)
          EXPECT_GE(s.hi[a] - s.lo[a], kGhost * (1 - 1e-9)) << ranks << " ranks, rank " << r;
      }
      EXPECT_EQ(std::count(owners.begin(), owners.end(), 1), static_cast<long>(kCellCount))
          << ranks << " ranks: a cell in no block or in two";
    }
  }
}

TEST(Bisection, EveryPointHasExactlyOneOwner) {
  for (int ranks = 1; ranks <= 17; ++ranks) {
    const auto cost = random_costs(kCellCount, 200U + static_cast<unsigned>(ranks));
    const auto d = every_rank(ranks, cost);
    for (const Vec3& x : probe_points(d[0], 7U + static_cast<unsigned>(ranks), 3000)) {
      const Vec3 clamped = x.cwiseMax(kLo).cwiseMin(kHi);
      int holders = 0, holder = -1;
      for (int r = 0; r < ranks; ++r) {
        if (d[0].block_of(r).contains(clamped)) {
          ++holders;
          holder = r;
        }
        if (x != clamped) {
          EXPECT_FALSE(d[0].block_of(r).contains(x)) << x.transpose();
        }
      }
      ASSERT_EQ(holders, 1) << ranks << " ranks, x = " << x.transpose();
      // A rod outside the domain goes to the block of the point clamped into it.
      EXPECT_EQ(d[0].owner_of(x), holder) << ranks << " ranks, x = " << x.transpose();
      for (int r = 0; r < ranks; ++r)
        EXPECT_EQ(d[static_cast<std::size_t>(r)].owns(x), r == holder);
    }
  }
}

// A cut at a cell face can miss its target cost by at most one slab of cells across the box it
// cuts: the cost below the cut grows in steps of one slab, the search takes the face nearest to
// the target, and the face on either side of the target is within one step of it. The test
// rebuilds the tree from the blocks (the first half of a rank range is the lower side) and checks
// every cut against the slabs of its own box.
void expect_cuts_within_one_slab(const std::vector<CellBlock>& blocks, int first, int count,
                                 const std::vector<double>& cost) {
  if (count == 1) return;
  const int lower_count = count / 2;
  const CellBlock box = bounding(blocks, first, count);
  const CellBlock lower = bounding(blocks, first, lower_count);
  const CellBlock upper = bounding(blocks, first + lower_count, count - lower_count);
  int axis = -1;
  for (std::size_t a = 0; a < 3; ++a)
    if (lower.hi[a] == upper.lo[a] && lower.lo[a] == box.lo[a] && upper.hi[a] == box.hi[a])
      axis = static_cast<int>(a);
  ASSERT_GE(axis, 0) << "ranks [" << first << ", " << first + count << ") are not cut in two";
  const auto a = static_cast<std::size_t>(axis);
  double widest_slab = 0;
  for (int t = box.lo[a]; t < box.hi[a]; ++t) {
    CellBlock slab = box;
    slab.lo[a] = t;
    slab.hi[a] = t + 1;
    widest_slab = std::max(widest_slab, cost_of(slab, kCells, cost));
  }
  const double target = cost_of(box, kCells, cost) * lower_count / count;
  EXPECT_LE(std::abs(cost_of(lower, kCells, cost) - target), widest_slab * (1 + 1e-12))
      << "ranks [" << first << ", " << first + count << ") cut along axis " << axis;
  expect_cuts_within_one_slab(blocks, first, lower_count, cost);
  expect_cuts_within_one_slab(blocks, first + lower_count, count - lower_count, cost);
}

TEST(Bisection, EachCutMissesItsShareByAtMostOneSlab) {
  for (int ranks = 2; ranks <= 17; ++ranks) {
    const auto cost = random_costs(kCellCount, 300U + static_cast<unsigned>(ranks));
    const auto d = Decomposition::bisection(kLo, kHi, kCells, kGhost, ranks, 0, cost);
    expect_cuts_within_one_slab(d.cell_blocks(), 0, ranks, cost);
    double total = 0;
    for (const double c : d.block_costs(cost)) total += c;
    double expected = 0;
    for (const double c : cost) expected += c;
    EXPECT_NEAR(total, expected, 1e-9 * expected);
  }
}

TEST(Bisection, NeighboursAreSymmetricAndMatchBoxDistances) {
  for (int ranks = 1; ranks <= 17; ++ranks) {
    const auto cost = random_costs(kCellCount, 400U + static_cast<unsigned>(ranks), ranks % 2);
    const auto d = every_rank(ranks, cost);
    for (int r = 0; r < ranks; ++r) {
      const auto& mine = d[static_cast<std::size_t>(r)].neighbours();
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));
      std::vector<int> expected;
      for (int s = 0; s < ranks; ++s)
        if (s != r && box_distance(d[0].block_of(r), d[0].block_of(s)) <= kGhost)
          expected.push_back(s);
      EXPECT_EQ(mine, expected) << ranks << " ranks, rank " << r;
      for (const int s : mine) {
        const auto& theirs = d[static_cast<std::size_t>(s)].neighbours();
        EXPECT_TRUE(std::find(theirs.begin(), theirs.end(), r) != theirs.end())
            << r << " has neighbour " << s << " but not the other way round";
      }
    }
  }
}

TEST(Bisection, GhostReachMatchesTheDistanceToEachBlock) {
  for (const int ranks : {1, 2, 5, 9, 16}) {
    const auto d = every_rank(ranks, random_costs(kCellCount, 500U + static_cast<unsigned>(ranks)));
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    for (int n = 0; n < 4000; ++n) {
      const Vec3 x = kLo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(kHi - kLo);
      for (int r = 0; r < ranks; ++r)
        EXPECT_EQ(d[0].within_ghost_width_of(r, x), distance_to_box(d[0].block_of(r), x) <= kGhost)
            << "rank " << r << ", x = " << x.transpose();
    }
  }
}

// A settled bed: cost only in the bottom tenth of a tall, thin box.
std::vector<double> settled_bed(double fill) {
  std::vector<double> cost(12 * 3 * 120, 0.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.8, 1.2);
  for (int k = 0; k < static_cast<int>(120 * fill); ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 12; ++i) cost[flat(kBedCells, i, j, k)] = u(rng);
  return cost;
}

TEST(Bisection, ASettledTallBedIsCutAcrossItsWidth) {
  const auto cost = settled_bed(0.1);
  for (const int ranks : {2, 4}) {
    const auto d =
        Decomposition::bisection(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, ranks, 0, cost);
    const auto& b = d.cell_blocks();
    // The first cut is along x: the lower half of the ranks lies left of it, the rest right.
    const int cut = b[static_cast<std::size_t>(ranks / 2)].lo[0];
    EXPECT_GT(cut, 0);
    for (int r = 0; r < ranks; ++r) {
      const auto& block = b[static_cast<std::size_t>(r)];
      if (r < ranks / 2) {
        EXPECT_LE(block.hi[0], cut) << ranks << " ranks, rank " << r;
      } else {
        EXPECT_GE(block.lo[0], cut) << ranks << " ranks, rank " << r;
      }
    }
    EXPECT_EQ(b[0].hi[2], ranks == 2 ? 120 : b[1].lo[2]);  // the whole height, or cut above
    const double balanced = Decomposition::imbalance(d.block_costs(cost));
    const auto slabs = Decomposition::slabs(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, ranks, 0);
    const double sliced = Decomposition::imbalance(slabs.block_costs(cost));
    EXPECT_LE(balanced, 1.1) << ranks << " ranks";
    EXPECT_GE(sliced, 0.95 * ranks) << ranks << " ranks: the bottom slab holds the whole bed";
  }
}

TEST(Bisection, ABubblingBedIsCutAcrossItsHeight) {
  const auto cost = settled_bed(0.8);
  const auto d = Decomposition::bisection(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, 2, 0, cost);
  const auto& b = d.cell_blocks();
  EXPECT_EQ(b[0].hi[0], 12);
  EXPECT_EQ(b[0].hi[2], b[1].lo[2]);
  EXPECT_LE(Decomposition::imbalance(d.block_costs(cost)), 1.05);
}

// With the gas grid cut along the blocks the rods and the cells must both be balanced: cutting
// columns first gives every block the whole height, so a bed that fills its lower part (here
// 0.8 of the height, which on its own is cut across its height) gives each block its share of
// both, where the plain bisection gives one block all the freeboard's cells.
TEST(Bisection, ColumnsFirstBalanceTheRodsAndTheCellsOfALayeredBed) {
  const auto cost = settled_bed(0.8);
  const std::vector<double> cells(cost.size(), 1.0);
  for (const int ranks : {2, 4, 6}) {
    const auto d =
        Decomposition::bisection(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, ranks, 0, cost, true);
    for (const CellBlock& b : d.cell_blocks()) {
      EXPECT_EQ(b.lo[2], 0) << ranks << " ranks";
      EXPECT_EQ(b.hi[2], 120) << ranks << " ranks";
    }
    // within one column of 3 x 120 cells of its share
    EXPECT_LE(Decomposition::imbalance(d.block_costs(cells)), 1.0 + ranks / 12.0) << ranks;
    EXPECT_LE(Decomposition::imbalance(d.block_costs(cost)), 1.0 + ranks / 12.0 + 0.05) << ranks;
  }
  const auto plain =
      Decomposition::bisection(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, 2, 0, cost);
  EXPECT_GT(Decomposition::imbalance(plain.block_costs(cells)), 1.05);
}

void expect_refused(int ranks, const std::array<int, 3>& cells, const Vec3& hi, double ghost,
                    const std::string& says) {
  const std::vector<double> cost(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), 1.0);
  try {
    (void)Decomposition::bisection(Vec3::Zero(), hi, cells, ghost, ranks, 0, cost);
    FAIL() << ranks << " ranks were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ranks");
    EXPECT_EQ(e.file(), "(command line)");
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(Bisection, TooManyRanksAreRefusedWithTheGridsLimit) {
  // 12 x 1 x 120 blocks of at least 6.5 mm (the depth's three 4.7 mm cells are one block).
  expect_refused(100000, kBedCells, kBedHi, kBedGhost, "at most 1440 blocks");
  expect_refused(100000, kBedCells, kBedHi, kBedGhost, "6.5 mm");
  // Side by side is an upper bound: halving the ranks at every cut reaches at most 992 of them
  // (a brute-force search over all cuts of 12 x 120 units agrees).
  expect_refused(100000, kBedCells, kBedHi, kBedGhost, "use at most 992 ranks");
  expect_refused(993, kBedCells, kBedHi, kBedGhost, "cannot make that many");
  expect_refused(0, kBedCells, kBedHi, kBedGhost, "at least 1");
  // 3 x 3 cells fit 9 blocks side by side, but halving 8 ranks needs two of the three columns
  // for each half of 4: bisection fits at most 7.
  const std::array<int, 3> three{3, 1, 3};
  const Vec3 box(0.03, 0.01, 0.03);
  expect_refused(8, three, box, 0.01, "use at most 7 ranks");
  expect_refused(9, three, box, 0.01, "use at most 7 ranks");
  const std::vector<double> cost(9, 1.0);
  EXPECT_EQ(Decomposition::bisection(Vec3::Zero(), box, three, 0.01, 7, 0, cost).ranks(), 7);
}

TEST(Bisection, BadCostsAndRanksNameTheirKey) {
  const auto expect_key = [](const auto& make, const std::string& key) {
    try {
      (void)make();
      FAIL() << "accepted; expected an error naming " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  std::vector<double> cost(kCellCount, 1.0);
  expect_key([&] { return Decomposition::bisection(kLo, kHi, kCells, kGhost, 4, 4, cost); },
             "rank");
  expect_key([&] { return Decomposition::bisection(kLo, kHi, kCells, kGhost, 4, -1, cost); },
             "rank");
  expect_key([&] { return Decomposition::slabs(kLo, kHi, kCells, kGhost, 0, 0); }, "ranks");
  const std::vector<double> short_cost(kCellCount - 1, 1.0);
  expect_key([&] { return Decomposition::bisection(kLo, kHi, kCells, kGhost, 4, 0, short_cost); },
             "cell_cost");
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    cost[77] = bad;
    expect_key([&] { return Decomposition::bisection(kLo, kHi, kCells, kGhost, 4, 0, cost); },
               "cell_cost");
  }
}

TEST(Bisection, SavedBlocksGiveTheSameOwnersAndNeighbours) {
  for (int ranks = 1; ranks <= 17; ++ranks) {
    const auto d = every_rank(ranks, random_costs(kCellCount, 600U + static_cast<unsigned>(ranks)));
    for (int r = 0; r < ranks; ++r) {
      const auto saved =
          Decomposition::from_cell_blocks(kLo, kHi, kCells, kGhost, d[0].cell_blocks(), r);
      EXPECT_EQ(saved.cell_blocks(), d[0].cell_blocks());
      EXPECT_EQ(saved.neighbours(), d[static_cast<std::size_t>(r)].neighbours());
      EXPECT_EQ(saved.owned_block().lo, d[static_cast<std::size_t>(r)].owned_block().lo);
      EXPECT_EQ(saved.owned_block().hi, d[static_cast<std::size_t>(r)].owned_block().hi);
      if (r > 0) continue;
      for (const Vec3& x : probe_points(d[0], 9U, 2000))
        ASSERT_EQ(saved.owner_of(x), d[0].owner_of(x)) << ranks << " ranks, x = " << x.transpose();
    }
  }
}

TEST(Bisection, BlocksThatDoNotTileTheGridAreRefused) {
  const std::array<int, 3> cells{3, 1, 3};
  const Vec3 box(0.03, 0.01, 0.03);
  const auto refused = [&](std::vector<CellBlock> blocks, const std::string& says) {
    try {
      (void)Decomposition::from_cell_blocks(Vec3::Zero(), box, cells, 0.0, std::move(blocks), 0);
      FAIL() << "accepted blocks that should fail with: " << says;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "cell_blocks") << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  const CellBlock all{{0, 0, 0}, {3, 1, 3}};
  refused({all, all}, "hold 18 cells");
  refused({CellBlock{{0, 0, 0}, {3, 1, 2}}}, "hold 6 cells");
  refused({CellBlock{{0, 0, 0}, {3, 1, 2}}, CellBlock{{0, 0, 1}, {3, 1, 4}}}, "outside");
  refused({CellBlock{{0, 0, 0}, {3, 1, 2}}, CellBlock{{0, 0, 2}, {0, 1, 3}}, all}, "empty");
  // Same cell count as the grid, but one block overlaps another and a corner is left out.
  refused({CellBlock{{0, 0, 0}, {2, 1, 3}}, CellBlock{{1, 0, 0}, {2, 1, 3}}}, "the blocks");
  // A pinwheel tiles the grid, but no cut across the whole grid separates its blocks.
  refused({CellBlock{{0, 0, 0}, {2, 1, 1}}, CellBlock{{2, 0, 0}, {3, 1, 2}},
           CellBlock{{1, 0, 2}, {3, 1, 3}}, CellBlock{{0, 0, 1}, {1, 1, 3}},
           CellBlock{{1, 0, 1}, {2, 1, 2}}},
          "no cut across");
  refused({}, "no blocks");
  try {
    (void)Decomposition::from_cell_blocks(Vec3::Zero(), box, cells, 0.0, {all}, 1);
    FAIL() << "rank 1 of 1 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rank");
  }
}

TEST(Slabs, EqualSlabsAlongZAtLeastTheGhostWidthThick) {
  for (const int ranks : {1, 2, 7, 64, 120}) {
    const auto d = Decomposition::slabs(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, ranks, 0);
    int z = 0;
    for (const CellBlock& b : d.cell_blocks()) {
      EXPECT_EQ(b.lo[2], z);
      EXPECT_EQ(b.hi[0], 12);
      EXPECT_EQ(b.hi[1], 3);
      EXPECT_GE(b.hi[2] - b.lo[2], 120 / ranks);
      EXPECT_LE(b.hi[2] - b.lo[2], 120 / ranks + 1);
      z = b.hi[2];
    }
    EXPECT_EQ(z, 120);
    // Owners through the tree agree with the slabs' boxes.
    for (int r = 0; r < ranks; ++r) {
      const SpatialBlock s = d.block_of(r);
      EXPECT_EQ(d.owner_of(Vec3(0.05, 0.007, s.lo.z())), r);
      EXPECT_EQ(d.owner_of(0.5 * (s.lo + s.hi)), r);
    }
  }
  try {
    (void)Decomposition::slabs(Vec3::Zero(), kBedHi, kBedCells, kBedGhost, 121, 0);
    FAIL() << "121 slabs of 120 cells were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ranks");
    EXPECT_NE(std::string(e.what()).find("at most 120 equal slabs"), std::string::npos) << e.what();
  }
}

TEST(Decomposition, OneRankIsTheWholeGridAndImbalanceIsMaxOverMean) {
  const std::vector<double> cost(kCellCount, 2.0);
  const auto one = Decomposition::bisection(kLo, kHi, kCells, kGhost, 1, 0, cost);
  const auto whole = Decomposition::whole(kLo, kHi, kCells, kGhost);
  EXPECT_EQ(one.cell_blocks(), whole.cell_blocks());
  EXPECT_EQ(one.domain_lo(), kLo);
  EXPECT_EQ(one.domain_hi(), kHi);
  EXPECT_TRUE(one.neighbours().empty());
  EXPECT_DOUBLE_EQ(one.block_costs(cost)[0], 2.0 * kCellCount);
  EXPECT_EQ(Decomposition::imbalance(std::vector<double>{3, 3, 3}), 1.0);
  EXPECT_EQ(Decomposition::imbalance(std::vector<double>{2, 1, 0}), 2.0);
  EXPECT_EQ(Decomposition::imbalance(std::vector<double>{0, 0}), 1.0);
  EXPECT_EQ(Decomposition::imbalance(std::vector<double>{}), 1.0);
}

}  // namespace
}  // namespace rodbed
