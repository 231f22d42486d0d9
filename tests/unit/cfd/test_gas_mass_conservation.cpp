// Mass conservation of the gas with a void fraction that changes in time: for constant gas
// density, sum over cells of V (eps - eps_old) / dt plus the volume flux out of the outlet
// minus U0 times the inlet area must vanish at every step, to within what the pressure solve
// leaves: |sum of cell residuals| <= sqrt(N) ||r||_2 <= sqrt(N) tol ||b||_2 <= N tol max|b_i|.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

TEST(GasMassConservation, BoundaryFluxBalancesStorageEveryStep) {
  GasSettings s;
  s.cells = {6, 3, 20};
  s.domain = Vec3(0.06, 0.015, 0.2);
  s.inlet_velocity = 0.5;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const Grid& g = f.grid;
  const Vec3 h = g.spacing();
  const double vol = g.cell_volume();
  const double inlet_area = s.domain[0] * s.domain[1];
  const double pi = std::numbers::pi;
  const double omega = 2 * pi * 5.0;  // storage rate comparable to the inlet flux
  const auto voidage = [&](const Vec3& x, double t) {
    return 0.6 + 0.25 * std::sin(pi * x[0] / s.domain[0]) * std::sin(pi * x[2] / s.domain[2]) *
                     std::sin(omega * t) * (0.8 + 0.2 * std::cos(2 * pi * x[1] / s.domain[1]));
  };
  const auto set_voidage = [&](double t) {
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const std::size_t c = g.index(i, j, k);
          f.voidage[c] = voidage(g.cell_centre(i, j, k), t);
          f.exchange_coefficient[c] = 3000.0 * (1 - f.voidage[c]);
        }
  };
  set_voidage(0.0);
  solver.initialise_hydrostatic();
  const double dt = 1e-3;
  double worst = 0;
  double max_storage = 0;
  for (int n = 1; n <= 200; ++n) {
    const std::vector<double> before = f.voidage;  // the step's previous void fraction
    set_voidage(n * dt);
    solver.step(dt);
    double storage = 0;
    double cell_scale = 0;
    for (std::size_t c = 0; c < g.cells(); ++c) {
      const double rate = vol * (f.voidage[c] - before[c]) / dt;
      storage += rate;
      cell_scale = std::max(cell_scale, std::abs(rate));
    }
    // outlet faces: eps of the top cell (the boundary-face rule of the discretisation)
    double outflow = 0;
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        outflow +=
            f.voidage[g.index(i, j, g.n[2] - 1)] * f.w[f.w_index(i, j, g.n[2])] * h[0] * h[1];
    const double imbalance = storage + outflow - s.inlet_velocity * inlet_area;
    cell_scale += s.inlet_velocity * h[0] * h[1];
    const double bound = static_cast<double>(g.cells()) * s.solver_tolerance * cell_scale * 10;
    ASSERT_LE(std::abs(imbalance), bound) << "step " << n;
    worst = std::max(worst, std::abs(imbalance) / (s.inlet_velocity * inlet_area));
    max_storage = std::max(max_storage, std::abs(storage) / (s.inlet_velocity * inlet_area));
    EXPECT_LT(solver.last_report().continuity_error, 1e-8) << "step " << n;
  }
  // the storage term really was exercised: a sizeable fraction of the inflow
  EXPECT_GT(max_storage, 0.2);
  std::printf("mass: worst imbalance %.2e of the inflow; storage up to %.2f of it\n", worst,
              max_storage);
}

}  // namespace
}  // namespace rodbed
