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

// N small rods to be poured into a closed 30 x 30 x 120 mm box (a dense bed once settled).
inline Case dense_box(long long n, int threads) {
  Case c = empty_case();
  c.particles = {small_rod(n)};
  c.walls.box = true;
  c.domain = Vec3(0.03, 0.03, 0.12);
  c.packing.insert_solids_fraction = 0.25;
  c.neighbour.skin = 0.2e-3;
  c.threads = threads;
  return c;
}

// Rotation that takes the body y axis to the unit vector `axis`.
inline Quat along(const Vec3& axis) {
  return Quat::FromTwoVectors(Vec3::UnitY(), axis);
}

}  // namespace rodbed::test
