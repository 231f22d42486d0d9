// A read-only view of a set of rods (positions, axes, velocities and sizes) that both the
// simulation's ParticleStore and a RodFrame read back from a snapshot convert to, so every
// measurement is written once and works at run time and in post-processing alike.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/io/rod_frame.hpp"

namespace rodbed::analysis {

struct RodView {
  std::span<const Vec3> position;
  std::span<const Vec3> axis;  // unit axis; its sign carries no meaning
  // Body -> world rotations where known (a ParticleStore); empty for a frame, which stores the
  // axis but not the roll about it.
  std::span<const Quat> orientation;
  std::span<const Vec3> velocity;  // may be empty where only geometry is needed
  std::span<const std::int32_t> shape;
  // Sizes either per rod (a RodFrame stores them) or per shape (a ParticleStore's table).
  std::span<const double> length_per_rod;    // total tip-to-tip length L_p (m)
  std::span<const double> diameter_per_rod;  // d_p (m)
  std::span<const RodShape> shapes;

  [[nodiscard]] std::size_t size() const { return position.size(); }
  [[nodiscard]] double diameter(std::size_t i) const {
    return diameter_per_rod.empty() ? 2.0 * shapes[shape[i]].radius : diameter_per_rod[i];
  }
  [[nodiscard]] double total_length(std::size_t i) const {
    return length_per_rod.empty() ? shapes[shape[i]].total_length() : length_per_rod[i];
  }
  // The shape table's own values where the view has one, so that measurements on a store see
  // the very numbers the DEM and the coupling use.
  [[nodiscard]] double shaft_length(std::size_t i) const {
    return diameter_per_rod.empty() ? shapes[shape[i]].shaft_length : total_length(i) - diameter(i);
  }
  [[nodiscard]] double volume(std::size_t i) const;
};

// The rods of a frame; throws InputError when the frame's arrays disagree in length.
RodView view_of(const RodFrame& frame);
// The owned rods [0, n_owned) of a store (ghosts are images and would be counted twice).
RodView view_of(const ParticleStore& store);

}  // namespace rodbed::analysis
