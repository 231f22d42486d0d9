// The rod-wall pass of the contact loop: each rod against the plane walls within its reach
// (NeighbourList's wall list), each end sphere's centre its own contact (docs/model.md 3.1), the
// contact frame built once (contact_frame.hpp) and handed to the same law as rod-rod contacts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/body_records.hpp"
#include "rodbed/dem/contact_params.hpp"
#include "rodbed/dem/walls.hpp"

namespace rodbed {

struct WallBatch {
  const BodyGeometry* geom = nullptr;   // by slot
  const BodyMotion* motion = nullptr;   // by slot
  const std::int32_t* shape = nullptr;  // by slot
  const Wall* walls = nullptr;
  const std::uint32_t* wall_begin = nullptr;  // walls of slot a: wall[wall_begin[a] .. [a + 1])
  const std::uint32_t* wall = nullptr;
  Vec3* history = nullptr;                  // tangential springs, two per listed wall (caps 0, 1)
  std::uint8_t* touching = nullptr;         // whether that cap touched at the last step
  const PairParams* params = nullptr;       // by shape: one cap on the wall
  const PairParams* params_flat = nullptr;  // by shape: both caps on (or near) the wall
  bool clip_normal = false;
  double dt = 0;
  double near = 0;  // gaps below it may close within half a step (near_contact_force)
};

// What the pass saw, for DemStats.
struct WallTally {
  std::size_t contacts = 0;
  double max_overlap = 0, max_overlap_fraction = 0;
  Vec3 force = Vec3::Zero();  // the walls' force on the rods (N)
};

// Slots [first, end): the walls' forces and torques added to force[a], torque[a] (each rod's
// sum formed locally and added once), what the pass saw added to sums. UpdateHistory: write the
// springs and touching flags back.
template <bool UpdateHistory>
void wall_contact_forces(const WallBatch& in, std::size_t first, std::size_t end, Vec3* force,
                         Vec3* torque, WallTally& sums);

}  // namespace rodbed
