// Small helpers shared by the DEM tests: a case without gas, walls or gravity unless asked.
#pragma once

#include "rodbed/case/case.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed::test {

inline ParticleSpec small_rod(long long count = 2) {
  ParticleSpec s;
  s.name = "rod";
  s.count = count;
  s.diameter = 1.5e-3;
  s.length = 6.0e-3;
  s.density = 1395.0;
  return s;
}

inline Case empty_case() {
  Case c;
  c.particles = {small_rod()};
  c.walls.box = false;
  c.gravity = Vec3::Zero();
  c.gas.enabled = false;
  c.coupling.enabled = false;
  c.threads = 1;
  return c;
}

// Rotation that takes the body y axis to the unit vector `axis`.
inline Quat along(const Vec3& axis) {
  return Quat::FromTwoVectors(Vec3::UnitY(), axis);
}

}  // namespace rodbed::test
