// The gas alone on a grid cut over the processes (each owns the cells of its block and holds a
// ghost layer of its neighbours'), against the same gas in one process (every rank also solves
// the whole grid alone as the reference). Both solve the pressure equation with the same
// multigrid solver to a relative residual of 1e-12, so the cut can change the pressure and
// velocities only by what that tolerance leaves: the predictor's red-black sweeps give the
// one-process values on any cut, and the sums of its norms differ in their last bits. The
// tolerances below are 1e-9 relative, a thousand times the solver's and far below anything a
// wrong ghost value could give (a missed neighbour changes a face velocity at order one).
//   - a non-uniform bed (void fraction, drag and rod velocity vary from cell to cell): five gas
//     steps of every field equal one process's, on the bisection's cut and on a cut across x and z;
//   - laminar duct flow and a porous column (the gas tests of tests/unit/cfd): the same steady
//     answers, and the column's pressure drop that of Model A's Darcy law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {
namespace {

constexpr double kTolerance = 1e-9;

Decomposition bisected(const GasSettings& s, const Communicator& comm) {
  const std::vector<double> cost(static_cast<std::size_t>(s.cells[0]) * s.cells[1] * s.cells[2],
                                 1.0);
  return Decomposition::bisection(Vec3::Zero(), s.domain, s.cells, 0.0, comm.size(), comm.rank(),
                                  cost);
}

// Blocks cut across x as well as z (and y at 4 ranks), so that ghosts meet at edges and corners.
Decomposition crosswise(const GasSettings& s, const Communicator& comm) {
  const auto& n = s.cells;
  std::vector<CellBlock> blocks;
  const int p = comm.size();
  const int x_cut = n[0] / 2, z_cut = n[2] / 3, y_cut = n[1] / 2;
  if (p == 1) blocks = {{{0, 0, 0}, n}};
  if (p == 2) blocks = {{{0, 0, 0}, {x_cut, n[1], n[2]}}, {{x_cut, 0, 0}, n}};
  if (p == 3)
    blocks = {{{0, 0, 0}, {x_cut, n[1], z_cut}},
              {{x_cut, 0, 0}, {n[0], n[1], z_cut}},
              {{0, 0, z_cut}, n}};
  if (p == 4)
    blocks = {{{0, 0, 0}, {x_cut, y_cut, z_cut}},
              {{0, y_cut, 0}, {x_cut, n[1], z_cut}},
              {{x_cut, 0, 0}, {n[0], n[1], z_cut}},
              {{0, 0, z_cut}, n}};
  return Decomposition::from_cell_blocks(Vec3::Zero(), s.domain, n, 0.0, blocks, comm.rank());
}

// Largest |a - b| over the whole grid's field, and the largest |a|.
struct Difference {
  double largest = 0, scale = 0;
};
template <class T>
Difference difference(const std::vector<T>& a, const std::vector<T>& b) {
  Difference d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if constexpr (std::is_same_v<T, double>) {
      d.largest = std::max(d.largest, std::abs(a[k] - b[k]));
      d.scale = std::max(d.scale, std::abs(a[k]));
    } else {
      d.largest = std::max(d.largest, (a[k] - b[k]).norm());
      d.scale = std::max(d.scale, a[k].norm());
    }
  }
  return d;
}

void expect_same_gas(const GasFields& cut, const GasFields& one, double pressure_scale,
                     const std::string& what) {
  double velocity_scale = 0;
  for (const auto* f : {&one.u, &one.v, &one.w})
    for (const double x : *f) velocity_scale = std::max(velocity_scale, std::abs(x));
  for (const auto& [name, a, b] : {std::tuple{"u", &cut.u, &one.u}, std::tuple{"v", &cut.v, &one.v},
                                   std::tuple{"w", &cut.w, &one.w}})
    EXPECT_LE(difference(*a, *b).largest, kTolerance * velocity_scale) << what << ": " << name;
  // the pressure less its hydrostatic and outlet part: what the solve leaves
  EXPECT_LE(difference(cut.pressure, one.pressure).largest, kTolerance * pressure_scale)
      << what << ": pressure";
  EXPECT_EQ(difference(cut.voidage, one.voidage).largest, 0.0) << what;
}

// A bed-like state: void fraction 0.4-1, drag, rod velocity and an explicit force vary from
// cell to cell (smooth, so that the flow stays physical), on the small bed's grid.
GasSettings bed_gas() {
  GasSettings s;
  s.cells = {12, 3, 36};
  s.domain = Vec3(0.1, 0.014, 0.3);
  s.inlet_velocity = 2.0;
  s.pressure_method = PressureMethod::multigrid;
  s.solver_tolerance = 1e-12;
  return s;
}

void fill_bed(GasSolver& gas) {
  GasFields& f = gas.fields();
  const Grid& g = f.grid;
  for (int k = g.stored.lo[2]; k < g.stored.hi[2]; ++k)
    for (int j = g.stored.lo[1]; j < g.stored.hi[1]; ++j)
      for (int i = g.stored.lo[0]; i < g.stored.hi[0]; ++i) {
        const Vec3 x = g.cell_centre(i, j, k);
        const std::size_t c = g.index(i, j, k);
        const double bed = std::clamp(1.0 - x[2] / 0.15, 0.0, 1.0);
        f.voidage[c] = 1.0 - 0.55 * bed * (0.8 + 0.2 * std::sin(60 * x[0] + 400 * x[1]));
        f.exchange_coefficient[c] = 3000.0 * bed * (1.0 + 0.3 * std::cos(80 * x[2] + 30 * x[0]));
        f.solids_velocity[c] =
            Vec3(0.05 * std::sin(50 * x[2]), 0.01, 0.1 * std::cos(40 * x[0])) * bed;
        f.explicit_source[c] = Vec3(20.0, -5.0, 50.0) * bed;
      }
}

TEST(DistributedGas, BedStepsEqualOneProcess) {
  const Communicator comm = Communicator::world();
  const GasSettings s = bed_gas();
  GasSolver one(s);
  fill_bed(one);
  one.initialise_hydrostatic();
  for (int n = 0; n < 5; ++n) one.step(1e-4);
  const double dp = one.pressure_drop();
  for (const auto& [name, cut] :
       {std::pair{"bisection", bisected(s, comm)}, std::pair{"crosswise", crosswise(s, comm)}}) {
    GasSolver gas(s, cut, comm, 1);
    EXPECT_EQ(gas.cut(), comm.size() > 1);
    if (gas.cut()) {  // every stored point not owned here is received once from its owner
      const Grid& g = gas.fields().grid;
      EXPECT_EQ(static_cast<long long>(gas.halo()->ghost_points(GasLattice::cells)),
                g.stored.count() - g.owned.count())
          << name;
      for (const GasLattice l : {GasLattice::x_faces, GasLattice::y_faces, GasLattice::z_faces}) {
        const LatticeBox all = stored_points(g.stored, l), mine = owned_points(g.owned, g.n, l);
        EXPECT_EQ(static_cast<long long>(gas.halo()->ghost_points(l)), all.count() - mine.count())
            << name;
      }
    }
    fill_bed(gas);
    gas.initialise_hydrostatic();
    for (int n = 0; n < 5; ++n) gas.step(1e-4);
    expect_same_gas(gas.gathered_fields(), one.fields(), dp, name);
    EXPECT_NEAR(gas.pressure_drop(), dp, kTolerance * dp) << name;
    const GasStepReport& r = gas.last_report();
    const GasStepReport& r1 = one.last_report();
    EXPECT_LE((r.exchange_force - r1.exchange_force).norm(), kTolerance * r1.exchange_force.norm())
        << name;
    EXPECT_LT(r.continuity_error, 1e-9) << name;
    EXPECT_NEAR(r.max_cfl, r1.max_cfl, kTolerance * r1.max_cfl) << name;
  }
}

TEST(DistributedGas, SetFromWholeAndGatherRoundTrip) {
  const Communicator comm = Communicator::world();
  const GasSettings s = bed_gas();
  GasSolver one(s);
  fill_bed(one);
  one.initialise_hydrostatic();
  one.step(1e-4);
  GasSolver gas(s, crosswise(s, comm), comm, 2);
  gas.set_from_whole(one.fields());
  const GasFields back = gas.gathered_fields();
  for (const auto& [a, b] :
       {std::pair{&back.u, &one.fields().u}, std::pair{&back.v, &one.fields().v},
        std::pair{&back.w, &one.fields().w}, std::pair{&back.pressure, &one.fields().pressure},
        std::pair{&back.voidage_old, &one.fields().voidage_old}})
    EXPECT_EQ(*a, *b);
  EXPECT_EQ(difference(back.solids_velocity, one.fields().solids_velocity).largest, 0.0);
  // and the next step from it equals the one-process step
  one.step(1e-4);
  gas.step(1e-4);
  expect_same_gas(gas.gathered_fields(), one.fields(), one.pressure_drop(), "continued");
}

// A re-cut (the rods' blocks changed at a rebuild) keeps the state exactly, and the steps after
// it equal those of a grid never re-cut.
TEST(DistributedGas, RecutKeepsTheState) {
  const Communicator comm = Communicator::world();
  const GasSettings s = bed_gas();
  GasSolver kept(s, bisected(s, comm), comm, 1);
  GasSolver moved(s, bisected(s, comm), comm, 1);
  for (GasSolver* g : {&kept, &moved}) {
    fill_bed(*g);
    g->initialise_hydrostatic();
    g->step(1e-4);
  }
  const GasFields before = moved.gathered_fields();
  moved.recut(crosswise(s, comm));
  EXPECT_EQ(moved.decomposition().cell_blocks(), crosswise(s, comm).cell_blocks());
  const GasFields after = moved.gathered_fields();
  EXPECT_EQ(after.u, before.u);
  EXPECT_EQ(after.w, before.w);
  EXPECT_EQ(after.pressure, before.pressure);
  EXPECT_EQ(after.voidage_old, before.voidage_old);
  EXPECT_EQ(after.exchange_coefficient, before.exchange_coefficient);
  for (int n = 0; n < 3; ++n) {
    kept.step(1e-4);
    moved.step(1e-4);
  }
  expect_same_gas(moved.gathered_fields(), kept.gathered_fields(), kept.pressure_drop(), "re-cut");
}

// A void fraction gone bad in one process's cells stops every process at that gas step with the
// same message (the others would otherwise wait in its next exchange).
TEST(DistributedGas, ABadCellInOneProcessStopsEveryProcess) {
  const Communicator comm = Communicator::world();
  const GasSettings s = bed_gas();
  GasSolver gas(s, crosswise(s, comm), comm, 1);
  fill_bed(gas);
  gas.initialise_hydrostatic();
  gas.step(1e-4);
  if (comm.rank() == comm.size() - 1) gas.fields().voidage[0] = -0.5;
  try {
    gas.step(1e-4);
    FAIL() << "the bad cell was not found";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("void fraction -0.5"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(comm.all(true));  // every process got here
}

// Laminar duct flow of tests/unit/cfd/test_gas_duct.cpp (8 cells across the depth), marched to
// its steady state.
TEST(DistributedGas, DuctFlowReachesTheOneProcessSteadyState) {
  const Communicator comm = Communicator::world();
  GasSettings s;
  s.cells = {40, 8, 12};
  s.domain = Vec3(0.1, 0.014, 0.1);
  s.inlet_velocity = 2e-3;
  s.gravity_on = false;
  s.pressure_method = PressureMethod::multigrid;
  s.solver_tolerance = 1e-12;
  const auto march = [&](GasSolver& gas) {
    gas.initialise_hydrostatic();
    for (int n = 0; n < 30; ++n) gas.step(0.5);
  };
  GasSolver one(s);
  march(one);
  const double dp = one.pressure_drop();
  // the fully developed gradient, within the discretisation error the unit test bounds
  EXPECT_GT(dp, 0.0);
  for (const auto& [name, cut] :
       {std::pair{"bisection", bisected(s, comm)}, std::pair{"crosswise", crosswise(s, comm)}}) {
    GasSolver gas(s, cut, comm, 1);
    march(gas);
    expect_same_gas(gas.gathered_fields(), one.fields(), dp, name);
    EXPECT_NEAR(gas.pressure_drop(), dp, kTolerance * dp) << name;
  }
}

// The porous column of tests/unit/cfd/test_gas_porous.cpp, taller: Model A's Darcy drop
// K U0 / eps^2 over the whole height.
TEST(DistributedGas, PorousColumnGivesModelADarcyDrop) {
  const Communicator comm = Communicator::world();
  GasSettings s;
  s.cells = {4, 2, 40};
  s.domain = Vec3(0.04, 0.02, 0.4);
  s.inlet_velocity = 1.0;
  s.wall_condition = WallCondition::free_slip;
  s.outlet_pressure = 101325.0;
  s.pressure_method = PressureMethod::multigrid;
  s.solver_tolerance = 1e-12;
  const double eps = 0.45, k_drag = 4000.0;
  GasSolver gas(s, crosswise(s, comm), comm, 1);
  auto& f = gas.fields();
  std::fill(f.voidage.begin(), f.voidage.end(), eps);
  std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), k_drag);
  gas.initialise_hydrostatic();
  for (int n = 0; n < 20; ++n) gas.step(1e-4);
  const double whole = k_drag * s.inlet_velocity / (eps * eps) * s.domain[2];
  EXPECT_NEAR(gas.pressure_drop(), whole, 1e-8 * whole);
  const GasFields all = gas.gathered_fields();
  for (int k = 1; k <= s.cells[2]; ++k)
    for (int j = 0; j < s.cells[1]; ++j)
      for (int i = 0; i < s.cells[0]; ++i)
        EXPECT_NEAR(all.w[all.w_index(i, j, k)], s.inlet_velocity / eps, 1e-9)
            << "face " << i << " " << j << " " << k;
}

}  // namespace
}  // namespace rodbed
