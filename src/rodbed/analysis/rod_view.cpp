#include "rodbed/analysis/rod_view.hpp"

#include <string>

#include "rodbed/core/error.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed::analysis {

double RodView::volume(std::size_t i) const {
  if (diameter_per_rod.empty()) return shapes[shape[i]].volume;
  // A frame stores each rod's sizes, not the shape table: the formula RodShape::make uses.
  return Spherocylinder::from_total_length(diameter(i), total_length(i)).volume();
}

RodView view_of(const RodFrame& frame) {
  const std::size_t n = frame.position.size();
  const auto check = [n](std::size_t m, const char* what) {
    if (m != n) {
      throw InputError("rod frame: " + std::string(what) + " has " + std::to_string(m) +
                       " entries for " + std::to_string(n) + " rods");
    }
  };
  check(frame.axis.size(), "axis");
  check(frame.length.size(), "length");
  check(frame.diameter.size(), "diameter");
  if (!frame.velocity.empty()) check(frame.velocity.size(), "velocity");
  if (!frame.shape.empty()) check(frame.shape.size(), "shape");
  RodView v;
  v.position = frame.position;
  v.axis = frame.axis;
  v.velocity = frame.velocity;
  v.shape = frame.shape;
  v.length_per_rod = frame.length;
  v.diameter_per_rod = frame.diameter;
  return v;
}

RodView view_of(const ParticleStore& store) {
  const std::size_t n = store.n_owned;
  RodView v;
  v.position = std::span<const Vec3>(store.position.data(), n);
  v.axis = std::span<const Vec3>(store.axis.data(), n);
  v.orientation = std::span<const Quat>(store.orientation.data(), n);
  v.velocity = std::span<const Vec3>(store.velocity.data(), n);
  v.shape = std::span<const std::int32_t>(store.shape.data(), n);
  v.shapes = store.shapes;
  return v;
}

}  // namespace rodbed::analysis
