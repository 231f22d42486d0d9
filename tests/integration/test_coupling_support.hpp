// Set-up shared by the coupling integration tests: a case built in code, the DEM system, the
// gas solver and the coupler that joins them.
#pragma once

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

}  // namespace rodbed::coupling_test
