// Rods as the pair kernels read them (pair_classify.hpp, shaft_reach.hpp): per rod 8 doubles
// x y z px py pz h R (centre, unit axis, half shaft, radius).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed::test {

struct RodRecords {
  std::vector<double> geom;
  void add(const Vec3& r, const Vec3& p, double h, double radius) {
    const Vec3 u = p.normalized();
    geom.insert(geom.end(), {r.x(), r.y(), r.z(), u.x(), u.y(), u.z(), h, radius});
  }
  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(geom.size() / 8); }
  [[nodiscard]] const double* record(std::uint32_t i) const {
    return geom.data() + 8 * std::size_t{i};
  }
};

}  // namespace rodbed::test
