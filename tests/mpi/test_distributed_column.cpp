// The CI column of CouplingFluidisedBed.SmallColumnBalancesItsWeight (1000 rods fluidised at
// 2 m/s, tests/integration/column_balance.hpp) with its rods spread over 2 processes: both
// momentum balances, the rods' (gas force + walls - momentum change = buoyant weight) and the
// gas's, hold within the same 99 % intervals as in one process, so nothing of the exchange is
// lost or counted twice between the processes. Run at 2 processes only (mpi.ranks2): at 3 and 4
// oversubscribed processes it would cost minutes and show nothing new.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "integration/column_balance.hpp"
#include "rodbed/parallel/communicator.hpp"

namespace rodbed {
namespace {

using namespace column_test;

TEST(DistributedColumn, SmallColumnBalancesItsWeightOverTwoProcesses) {
  const Communicator comm = Communicator::world();
  if (comm.size() != 2) GTEST_SKIP() << "runs at 2 processes (mpi.ranks2)";
  Case c = bed_case(2.0, 0.05, 0.3);
  c.contact.friction_wall = 0;
  c.gas.wall_condition = "free_slip";
  const ColumnResult r = run_column(c, 1000, 0.6, 2.0, 0.2, &comm);
  expect_column_balance(r, true);
  // the pressure drop carries the weight the plate does not, as in one process
  EXPECT_NEAR(r.pressure_drop,
              r.weight - r.walls + r.momentum - r.momentum_flux + r.pressure_discretisation,
              t99(r.batches - 1) * r.standard_error + 2e-4 * r.weight);
}

// Slow (RODBED_SLOW_TESTS=1, scripts/slow-tests.sh): the 4000-rod column of
// CouplingFluidisedBed.FluidisedBedCarriesItsWeight over 2 processes, with its assertions.
TEST(DistributedColumn, FluidisedBedCarriesItsWeightOverTwoProcesses) {
  const char* slow = std::getenv("RODBED_SLOW_TESTS");
  if (slow == nullptr || std::string(slow) != "1") GTEST_SKIP() << "set RODBED_SLOW_TESTS=1";
  const Communicator comm = Communicator::world();
  if (comm.size() != 2) GTEST_SKIP() << "runs at 2 processes";
  const Case c = bed_case(2.0, 0.1, 0.5);
  const ColumnResult r = run_column(c, 4000, 1.0, 6.0, 0.5, &comm);
  expect_slow_column_carries_its_weight(c, r, comm.is_root());
}

}  // namespace
}  // namespace rodbed
