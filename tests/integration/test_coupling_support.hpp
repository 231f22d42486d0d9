// Set-up shared by the coupling integration tests: a case built in code, the DEM system, the
// gas solver and the coupler that joins them.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "rodbed/case/case.hpp"
#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed::coupling_test {

inline Case small_rod_case() {
  Case c;
  c.name = "coupling_test";
  ParticleSpec p;
  p.name = "rod";
  p.count = 0;  // rods are placed by the test
  p.diameter = 1.5e-3;
  p.length = 6e-3;
  p.density = 1395;
  c.particles = {p};
  c.coupling.preset = "custom";
  c.threads = 1;
  return c;
}

// Rod axis (body y) turned onto the world direction `axis`.
inline Quat orient(const Vec3& axis) {
  return Quat::FromTwoVectors(Vec3::UnitY(), axis.normalized());
}

struct Rig {
  Case c;
  std::unique_ptr<DemSystem> dem;
  std::unique_ptr<GasSolver> gas;
  std::unique_ptr<Coupler> coupler;

  explicit Rig(const Case& cs) : c(cs) {
    dem = std::make_unique<DemSystem>(c);
    gas = std::make_unique<GasSolver>(GasSettings::from_case(c));
  }
  // After the rods are placed: void fraction, then the gas initial state that uses it
  // (CouplerStart::fresh).
  void start() {
    dem->rebuild_neighbours();
    coupler =
        std::make_unique<Coupler>(CouplerSettings::from_case(c), *dem, *gas, CouplerStart::fresh);
  }
};

// The exchange of one coupled step conserves momentum: the drag + lift given to the rods equals,
// to round-off of their size, minus what the gas took (the coupler's sum over cells, and the
// gas solver's own account of its momentum equations plus what the side walls hold).
inline void expect_exchange_balance(const CouplingReport& r, int step) {
  const double scale = r.drag.norm() + r.lift.norm();
  ASSERT_GT(scale, 0);
  EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(), 1e-12 * scale) << "step " << step;
  const Vec3 solver_side = r.gas.exchange_force + r.gas.exchange_force_on_walls;
  EXPECT_LT((r.force_on_particles + solver_side).norm(), 1e-12 * scale) << "step " << step;
  EXPECT_NEAR(r.solids_volume_grid, r.solids_volume_rods, 1e-12 * r.solids_volume_rods);
}

}  // namespace rodbed::coupling_test
