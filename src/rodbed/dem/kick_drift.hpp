// The first half of a velocity-Verlet DEM step for each rod: half kick with the step's forces,
// drift of the centre, exact free turn of the symmetric top (rigid_body.hpp), the predicted
// end-of-step velocities, the copies the pair loop reads (body_records.hpp) and the neighbour
// list's skin test. With AVX2 four rods go at once; a group whose turn is too large for the
// Taylor sine (or whose quaternion needs a full normalisation) goes through the scalar path.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/body_records.hpp"

namespace rodbed {

struct KickDrift {
  // By rod index; position, orientation, axis, velocity and omega are updated in place.
  Vec3* position = nullptr;
  Quat* orientation = nullptr;
  Vec3* axis = nullptr;
  Vec3* velocity = nullptr;  // out: predicted at the end of the step
  Vec3* omega = nullptr;     // out: predicted at the end of the step
  const Vec3* force = nullptr;
  const Vec3* torque = nullptr;
  const std::int32_t* shape = nullptr;
  const ShapeConstants* shapes = nullptr;
  Vec3* v_half = nullptr;  // out: half-step velocity
  Vec3* l_half = nullptr;  // out: half-step world-frame angular momentum
  // The pair loop's copies, written at slot[i].
  BodyGeometry* geom = nullptr;
  BodyMotion* motion = nullptr;
  std::int32_t* slot_shape = nullptr;  // the rods' shapes by slot
  const std::uint32_t* slot = nullptr;
  // The neighbour list's cap centres at its build and the squared displacement it allows.
  const Vec3* cap_minus = nullptr;
  const Vec3* cap_plus = nullptr;
  double skin_limit2 = 0;
  double dt = 0;
};

struct KickDriftResult {
  double v2 = 0;       // largest |v|^2
  double w2 = 0;       // largest (|omega| x reach)^2
  bool moved = false;  // a cap moved further than the skin allows since the build
};

// Rods [begin, end).
KickDriftResult kick_drift(const KickDrift& in, std::size_t begin, std::size_t end);

// One rod at a time: the reference of the tests and the path of builds without AVX2.
KickDriftResult kick_drift_scalar(const KickDrift& in, std::size_t begin, std::size_t end);

// The second half kick of rods [begin, end) with the new force and torque: velocity and omega
// from the half-step velocity and angular momentum (fields used: velocity, omega, v_half,
// l_half, force, torque, axis, shape, shapes, dt).
void second_half_kick(const KickDrift& in, std::size_t begin, std::size_t end);
void second_half_kick_scalar(const KickDrift& in, std::size_t begin, std::size_t end);

}  // namespace rodbed
