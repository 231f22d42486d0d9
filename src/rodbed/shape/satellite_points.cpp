#include "rodbed/shape/satellite_points.hpp"

#include <cmath>

#include "rodbed/core/constants.hpp"

namespace rodbed {
namespace {

// Volume and first axial moment of the part 0 <= y <= s of a spherocylinder (axis y, cap
// centres at +-h, radius r): cross-section pi r^2 in the shaft, pi (r^2 - (y - h)^2) in the cap.
struct HalfRod {
  double r, h;
  [[nodiscard]] double volume(double s) const {
    if (s <= h) return kPi * r * r * s;
    const double z = s - h;
    return kPi * r * r * h + kPi * (r * r * z - z * z * z / 3.0);
  }
  [[nodiscard]] double moment(double s) const {
    if (s <= h) return 0.5 * kPi * r * r * s * s;
    const double z = s - h;
    return 0.5 * kPi * r * r * h * h +
           kPi * (h * (r * r * z - z * z * z / 3.0) + 0.5 * r * r * z * z - 0.25 * z * z * z * z);
  }
  [[nodiscard]] double section_radius(double y) const {
    return y <= h ? r : std::sqrt(std::max(0.0, r * r - (y - h) * (y - h)));
  }
};

}  // namespace

SatellitePattern SatellitePattern::of_rod(double radius, double shaft_length) {
  const HalfRod rod{radius, 0.5 * shaft_length};
  const double end = rod.h + radius;
  const double half = rod.volume(end);
  // b with volume(b) = half / 2; the volume is monotone in s, so bisection is safe.
  double lo = 0, hi = end;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * end; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rod.volume(mid) < 0.5 * half ? lo : hi) = mid;
  }
  SatellitePattern p;
  p.slab_boundary = 0.5 * (lo + hi);
  const double vb = rod.volume(p.slab_boundary);
  p.inner_centroid = rod.moment(p.slab_boundary) / vb;
  p.outer_centroid = (rod.moment(end) - rod.moment(p.slab_boundary)) / (half - vb);
  const double centroids[4] = {-p.outer_centroid, -p.inner_centroid, p.inner_centroid,
                               p.outer_centroid};
  int k = 0;
  for (double y : centroids) {
    const double rho = rod.section_radius(std::abs(y)) / std::sqrt(2.0);
    p.body[static_cast<std::size_t>(k++)] = Vec3(rho, y, 0);
    p.body[static_cast<std::size_t>(k++)] = Vec3(0, y, rho);
    p.body[static_cast<std::size_t>(k++)] = Vec3(-rho, y, 0);
    p.body[static_cast<std::size_t>(k++)] = Vec3(0, y, -rho);
  }
  return p;
}

}  // namespace rodbed
