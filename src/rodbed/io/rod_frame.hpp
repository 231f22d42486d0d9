// One snapshot of the rods as the analysis sees it: what a rod snapshot file holds.
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct RodFrame {
  double time = 0;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> shape;
  std::vector<Vec3> position;
  std::vector<Vec3> axis;
  std::vector<Vec3> velocity;
  std::vector<Vec3> omega;
  std::vector<std::int32_t> coordination;  // contacts with positive overlap (rods only)
  std::vector<double> length;              // total length L_p of each rod (m)
  std::vector<double> diameter;            // d_p of each rod (m)
  [[nodiscard]] std::size_t size() const { return id.size(); }
};

}  // namespace rodbed
