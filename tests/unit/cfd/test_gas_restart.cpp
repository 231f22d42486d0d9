// The gas state is the fields alone (velocities, pressure, void fractions, exchange terms):
// a solver that takes over the fields of another mid-run continues bit-identically, which
// is what checkpoints rely on.
#include <gtest/gtest.h>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

TEST(GasRestart, CopyingTheFieldsContinuesBitIdentically) {
  GasSettings s;
  s.cells = {6, 3, 24};
  s.domain = Vec3(0.05, 0.014, 0.2);
  s.inlet_velocity = 1.2;
  GasSolver first(s);
  GasFields& f = first.fields();
  for (std::size_t c = 0; c < f.voidage.size(); ++c) {
    f.voidage[c] = c < f.voidage.size() / 3 ? 0.45 + 0.1 * static_cast<double>(c % 7) / 7 : 1.0;
    f.exchange_coefficient[c] = f.voidage[c] < 1 ? 3000.0 : 0.0;
  }
  first.initialise_hydrostatic();
  for (int n = 0; n < 30; ++n) first.step(1e-4);
  GasSolver second(s);
  second.fields() = first.fields();
  for (int n = 0; n < 30; ++n) {
    first.step(1e-4);
    second.step(1e-4);
  }
  const GasFields& a = first.fields();
  const GasFields& b = second.fields();
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.pressure, b.pressure);
  // and the flow is not trivial: there is lateral motion to reproduce
  double lateral = 0;
  for (const double v : a.u) lateral = std::max(lateral, std::abs(v));
  EXPECT_GT(lateral, 1e-3);
}

}  // namespace
}  // namespace rodbed
