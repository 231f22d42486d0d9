// A contact's persistent state in a form independent of the engine's internal storage: what a
// checkpoint writes and reads back. Particle-particle contacts name both global IDs (id_i <
// id_j); wall contacts name the rod, the wall index and which end (0: -L/2 cap, 1: +L/2 cap).
#pragma once

#include <cstdint>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct ContactRecord {
  std::int64_t id_i = 0;
  std::int64_t id_j = -1;                       // -1 for a wall contact
  std::int32_t wall = -1;                       // wall index for a wall contact
  std::int32_t end = 0;                         // rod end for a wall contact
  Vec3 tangential_displacement = Vec3::Zero();  // elastic tangential spring delta_t (m)
};

}  // namespace rodbed
