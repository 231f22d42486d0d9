// Everything the DEM engine needs, taken from a case (particles, walls, contact, gravity,
// neighbour.skin, threads) so that the engine itself does not depend on the case file layout
// and tests can set it up directly.
#pragma once

#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/core/types.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/dem/walls.hpp"

namespace rodbed {

struct DemSettings {
  std::vector<RodShape> shapes;  // one per species, in the order of the case's particles
  std::vector<Wall> walls;
  ContactSpec contact;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double skin = 0.5e-3;  // the neighbour list's skin (m)
  // Over several processes: the imbalance (busiest / mean cost) above which a rebuild re-cuts.
  double rebalance_above = 1.1;
  int threads = 0;  // 0: OpenMP's default

  static DemSettings from_case(const Case& c);
};

}  // namespace rodbed
