// The coupled step over processes, with the gas grid whole on every process (each process
// deposits the satellites of its own rods, the cell sums are added over all processes in rank
// order, and every process solves the same gas) and with the gas grid cut along the rods' blocks
// (satellites near a cut deposit into ghost cells, summed into their owners; each process solves
// its own cells, the pressure in one hypre system over all). Against the same step in one
// process (every rank also steps the whole bed alone as the reference):
//   - the first exchange's void fraction, exchange coefficient and pressure, and every rod's
//     fluid force, equal one process's to round-off (whole gas) or, where the multigrid solve
//     to a relative residual of 1e-12 enters (pressure, and through it the forces), to 1e-9;
//   - the momentum handed to the gas equals minus what the rods receive at every step, and the
//     deposited solids volume equals the rods' volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "integration/test_coupling_support.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/coupling/coupler_settings.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/sim/gas_setup.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {
namespace {

const std::string kPacked = std::string(RODBED_SOURCE_DIR) + "/cases/packed/small_bed_seed1.h5";

Case coupled_small_bed() {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  c.threads = 1;
  c.gas.inlet_velocity = 2.0;
  c.coupling.lift = "anisotropic_drag";  // every exchange term in play
  c.coupling.torque = "zastawny";
  c.coupling.rotational_torque = "stokes_dennis";
  return c;
}

struct CoupledBed {
  std::unique_ptr<DemSystem> dem;
  std::unique_ptr<GasSolver> gas;
  std::unique_ptr<Coupler> coupler;
};

enum class Layout { one_process, gas_whole, gas_cut };

// The packed bed in one process, or spread over COMM's processes with the gas whole on each or
// cut along the rods' blocks, with a fresh coupled start.
CoupledBed coupled_bed(const Case& c, const Communicator& comm, Layout layout) {
  CoupledBed b;
  b.dem = std::make_unique<DemSystem>(c);
  (void)load_state(kPacked, c, *b.dem, nullptr);
  if (layout != Layout::one_process)
    spread_bed(c, *b.dem, comm, nullptr,
               layout == Layout::gas_cut ? kCutGasCostWeights : kDemCostWeights);
  GasSettings gas = GasSettings::from_case(c);
  if (layout == Layout::gas_cut) {
    const Decomposition& d = b.dem->halo().decomposition();
    gas.solver_tolerance = 1e-12;
    b.gas = std::make_unique<GasSolver>(gas, d, comm, gas_ghost_layers(d));
  } else {
    b.gas = std::make_unique<GasSolver>(gas);
  }
  b.coupler =
      std::make_unique<Coupler>(CouplerSettings::from_case(c), *b.dem, *b.gas, CouplerStart::fresh);
  return b;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

double largest_magnitude(const std::vector<double>& a) {
  double m = 0;
  for (const double x : a) m = std::max(m, std::abs(x));
  return m;
}

std::string layout_name(const ::testing::TestParamInfo<Layout>& p) {
  return p.param == Layout::gas_cut ? "GasCut" : "GasWhole";
}

class FirstExchange : public ::testing::TestWithParam<Layout> {};

TEST_P(FirstExchange, EqualsOneProcess) {
  const Communicator comm = Communicator::world();
  const Case c = coupled_small_bed();
  const bool cut = GetParam() == Layout::gas_cut;
  CoupledBed one = coupled_bed(c, comm, Layout::one_process);
  CoupledBed many = coupled_bed(c, comm, GetParam());
  EXPECT_EQ(many.gas->cut(), cut && comm.size() > 1);
  one.coupler->exchange();
  many.coupler->exchange();
  const GasFields& a = one.gas->fields();
  const GasFields b = many.gas->gathered_fields();
  const double solve = cut ? 1e-9 : 1e-12;  // what the pressure solve leaves
  // A cell's solids volume is a sum of about 300 satellite shares, added in another order over
  // the processes: a few hundred ulps of the cell volume at most, far below 1e-12.
  const double dv = largest_difference(a.voidage, b.voidage);
  const double dk = largest_difference(a.exchange_coefficient, b.exchange_coefficient) /
                    largest_magnitude(a.exchange_coefficient);
  // The direct pressure solve is exact to round-off, amplified by the matrix's condition.
  const double dp = largest_difference(a.pressure, b.pressure) / largest_magnitude(a.pressure);
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(dk, 1e-12);
  EXPECT_LT(dp, solve);
  // Every rod's fluid force and torque, by ID, against the one-process force scale.
  std::map<std::int64_t, std::size_t> at;
  const ParticleStore& ref = one.dem->particles();
  for (std::size_t i = 0; i < ref.n_owned; ++i) at[ref.id[i]] = i;
  double force_scale = 0, torque_scale = 0;
  for (std::size_t i = 0; i < ref.n_owned; ++i) {
    force_scale = std::max(force_scale, ref.fluid_force[i].norm());
    torque_scale = std::max(torque_scale, ref.fluid_torque[i].norm());
  }
  const ParticleStore& ps = many.dem->particles();
  double df = 0, dt = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const std::size_t j = at.at(ps.id[i]);
    df = std::max(df, (ps.fluid_force[i] - ref.fluid_force[j]).norm() / force_scale);
    dt = std::max(dt, (ps.fluid_torque[i] - ref.fluid_torque[j]).norm() / torque_scale);
  }
  df = comm.max(df);
  dt = comm.max(dt);
  EXPECT_LT(df, solve);
  EXPECT_LT(dt, solve);
  EXPECT_EQ(comm.sum(ps.n_owned), ref.n_owned);
  const CouplingReport& r1 = one.coupler->last_report();
  const CouplingReport& rn = many.coupler->last_report();
  EXPECT_NEAR(rn.solids_volume_grid, r1.solids_volume_grid, 1e-12 * r1.solids_volume_grid);
  EXPECT_EQ(rn.capped_cells, r1.capped_cells);
  EXPECT_LE((rn.force_on_gas - r1.force_on_gas).norm(), solve * r1.force_on_gas.norm());
  if (comm.is_root())
    std::printf(
        "%d processes, gas %s: void fraction %.2e, exchange coefficient %.2e, pressure %.2e, "
        "rod force %.2e, rod torque %.2e (relative)\n",
        comm.size(), cut ? "cut" : "whole", dv, dk, dp, df, dt);
}

INSTANTIATE_TEST_SUITE_P(DistributedCoupling, FirstExchange,
                         ::testing::Values(Layout::gas_whole, Layout::gas_cut), layout_name);

class MomentumBalance : public ::testing::TestWithParam<Layout> {};

TEST_P(MomentumBalance, HoldsEveryStep) {
  const Communicator comm = Communicator::world();
  const Case c = coupled_small_bed();
  CoupledBed many = coupled_bed(c, comm, GetParam());
  for (int s = 0; s < 10; ++s) {
    many.coupler->step();
    coupling_test::expect_exchange_balance(many.coupler->last_report(), s);
  }
}

INSTANTIATE_TEST_SUITE_P(DistributedCoupling, MomentumBalance,
                         ::testing::Values(Layout::gas_whole, Layout::gas_cut), layout_name);

// A coupled run's checkpoint loaded here (gas whole or cut over these processes, by
// RODBED_RESAVE_SPREAD) and saved at once: check_mpi_runs.py compares the files.
TEST(DistributedCoupling, ResavesACoupledStateUnchanged) {
  const char* from = std::getenv("RODBED_RESAVE_COUPLED_FROM");
  const char* to = std::getenv("RODBED_RESAVE_COUPLED_TO");
  const char* spread = std::getenv("RODBED_RESAVE_SPREAD");
  if (from == nullptr || to == nullptr || spread == nullptr)
    GTEST_SKIP() << "run by check_mpi_runs.py";
  const Communicator comm = Communicator::world();
  Case c = coupled_small_bed();
  c.gas.over_processes = spread;
  DemSystem dem(c);
  const GasSettings s = GasSettings::from_case(c);
  GasFields saved{Grid(s.cells, s.domain)};
  const SavedState st = load_state(from, c, dem, &saved);
  spread_bed(c, dem, comm, &st.cut, run_cost_weights(c, comm.size()));
  const std::unique_ptr<GasSolver> gas = make_gas(c, dem, &saved);
  EXPECT_EQ(gas->cut(), std::string(spread) == "cut" && comm.size() > 1);
  GasFields buffer;
  save_state(to, st.kind, c, dem, whole_gas_fields(gas.get(), buffer), st.meta.gas_steps, st.meta);
}

}  // namespace
}  // namespace rodbed
