// The two views of one process's part of the bed: the block of gas cells it owns and the box of
// the particle domain those cells cover.
#pragma once

#include <array>

#include "rodbed/core/types.hpp"

namespace rodbed {

// Cells [lo, hi) along each axis of the gas grid.
struct CellBlock {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  [[nodiscard]] long long count() const {
    return static_cast<long long>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
  [[nodiscard]] bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  friend bool operator==(const CellBlock&, const CellBlock&) = default;
};

// The box [lo, hi) of the particle domain a block covers; the domain's upper faces belong to
// the blocks that touch them, so that every point of the closed domain has one owner.
struct SpatialBlock {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::array<bool, 3> at_upper_face{true, true, true};
  [[nodiscard]] bool contains(const Vec3& x) const;
};

}  // namespace rodbed
