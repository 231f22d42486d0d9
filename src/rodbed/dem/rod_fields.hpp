// The particle store's per-rod fields, written once: X(type, name, uses) for each. The store's
// arrays, add/clear/reserve/permute/swap, checkpoint read and write and the packing of one rod
// for migration (rod_pack.hpp) are all generated from this list, so adding a field is one line
// here (its type needs a FieldValue, field_value.hpp). Checkpoint datasets are
// /particles/<name>. A test build adds fields through RODBED_EXTRA_FIELDS_HEADER.
#pragma once

#include "rodbed/dem/field_value.hpp"

#ifdef RODBED_EXTRA_FIELDS_HEADER
#include RODBED_EXTRA_FIELDS_HEADER
#endif
#ifndef RODBED_EXTRA_ROD_FIELDS
#define RODBED_EXTRA_ROD_FIELDS(X)
#endif

// id: stable global ID. shape: index into the shape table. position: centre of mass (m).
// orientation: body -> world rotation. axis: unit rod axis in the world frame, R(q) e_y (kept,
// not recomputed, so that it reads back bit for bit). velocity (m/s) and omega (rad/s, world
// frame). force and torque: the totals of the current step (N, N m, world frame), which the next
// half kick uses. fluid_force and fluid_torque: the gas's, held fixed over the DEM sub-steps of
// one gas step. A ghost needs what a contact with it reads: shape, pose and velocities.
#define RODBED_ROD_FIELDS(X)                                \
  X(std::int64_t, id, kTravels | kGhost | kCheckpointed)    \
  X(std::int32_t, shape, kTravels | kGhost | kCheckpointed) \
  X(Vec3, position, kTravels | kGhost | kCheckpointed)      \
  X(Quat, orientation, kTravels | kGhost | kCheckpointed)   \
  X(Vec3, axis, kTravels | kGhost | kCheckpointed)          \
  X(Vec3, velocity, kTravels | kGhost | kCheckpointed)      \
  X(Vec3, omega, kTravels | kGhost | kCheckpointed)         \
  X(Vec3, force, kTravels | kCheckpointed)                  \
  X(Vec3, torque, kTravels | kCheckpointed)                 \
  X(Vec3, fluid_force, kTravels | kCheckpointed)            \
  X(Vec3, fluid_torque, kTravels | kCheckpointed)           \
  RODBED_EXTRA_ROD_FIELDS(X)
