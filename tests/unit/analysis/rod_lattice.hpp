// Rods placed on regular lattices for the analysis tests: positions, axes and sizes are known,
// so the measured profiles, angles and contacts are too.
#pragma once

#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/io/rod_frame.hpp"

namespace rodbed::test {

inline void add_rod(RodFrame& f, const Vec3& position, const Vec3& axis, double diameter,
                    double length, const Vec3& velocity = Vec3::Zero(), int coordination = 0) {
  f.id.push_back(static_cast<std::int64_t>(f.id.size()));
  f.shape.push_back(0);
  f.position.push_back(position);
  f.axis.push_back(axis.normalized());
  f.velocity.push_back(velocity);
  f.omega.push_back(Vec3::Zero());
  f.coordination.push_back(coordination);
  f.length.push_back(length);
  f.diameter.push_back(diameter);
}

// Axis in the x-z plane at angle alpha from the vertical (positive towards +x).
inline Vec3 axis_at_deg(double alpha_deg) {
  const double a = alpha_deg * kPi / 180.0;
  return {std::sin(a), 0.0, std::cos(a)};
}

}  // namespace rodbed::test
