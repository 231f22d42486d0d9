// The 16 satellite points that carry a rod's volume to the gas grid (Mahajan et al. 2018,
// section 5.3, Fig. 10; positions as chosen in docs/model.md section 6). The rod is
// cut into 4 slabs of equal volume along its axis (boundaries at 0 and +-b); each slab holds 4
// points at its axial centroid, at azimuths 0, 90, 180 and 270 deg (8 points in each of two
// perpendicular planes through the axis) and at radius rho / sqrt(2), rho being the rod's
// cross-section radius at that centroid (R in the shaft). Each point carries V_p / 16. Works
// for any radius and shaft length, spheres (L = 0) included.
#pragma once

#include <array>

#include "rodbed/core/types.hpp"

namespace rodbed {

inline constexpr int kSatellites = 16;

struct SatellitePattern {
  double slab_boundary = 0;              // b: the slabs are [-end, -b], [-b, 0], [0, b], [b, end]
  double inner_centroid = 0;             // axial centroid of the slabs [0, b]
  double outer_centroid = 0;             // axial centroid of the slabs [b, end]
  std::array<Vec3, kSatellites> body{};  // body frame, rod axis along y

  static SatellitePattern of_rod(double radius, double shaft_length);
};

}  // namespace rodbed
