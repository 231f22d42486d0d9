#include "rodbed/analysis/contact_count.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace rodbed::analysis {

double segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double aa = d1.squaredNorm(), ee = d2.squaredNorm(), f = d2.dot(r);
  const double tiny = 1e-30;
  double s = 0, t = 0;
  if (aa <= tiny && ee <= tiny) return r.norm();
  if (aa <= tiny) {
    t = std::clamp(f / ee, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (ee <= tiny) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = aa * ee - b * b;
      // Parallel segments: any s is a closest point of the lines; start from s = 0 and clamp.
      s = denom > 1e-14 * aa * ee ? std::clamp((b * f - c * ee) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / ee;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / aa, 0.0, 1.0);
      }
    }
  }
  return ((a0 + s * d1) - (b0 + t * d2)).norm();
}

std::vector<std::int32_t> count_contacts(const RodView& rods) {
  const std::size_t n = rods.size();
  std::vector<std::int32_t> cn(n, 0);
  if (n == 0) return cn;
  double reach = 0;  // largest tip-to-tip length: pairs further apart than this cannot touch
  for (std::size_t i = 0; i < n; ++i) reach = std::max(reach, rods.total_length(i));
  const auto key = [reach](const Vec3& x) {
    const auto c = [reach](double v) { return static_cast<std::int64_t>(std::floor(v / reach)); };
    return std::array<std::int64_t, 3>{c(x.x()), c(x.y()), c(x.z())};
  };
  const auto hash = [](const std::array<std::int64_t, 3>& k) {
    return static_cast<std::size_t>((k[0] * 73856093) ^ (k[1] * 19349663) ^ (k[2] * 83492791));
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::size_t>, decltype(hash)> cells(
      n, hash);
  for (std::size_t i = 0; i < n; ++i) cells[key(rods.position[i])].push_back(i);

  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 pi = rods.axis[i].normalized() * (0.5 * rods.shaft_length(i));
    const Vec3 a0 = rods.position[i] - pi, a1 = rods.position[i] + pi;
    const auto k = key(rods.position[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i) continue;
            const double touch = 0.5 * (rods.diameter(i) + rods.diameter(j));
            if ((rods.position[j] - rods.position[i]).norm() >
                0.5 * (rods.total_length(i) + rods.total_length(j))) {
              continue;
            }
            const Vec3 pj = rods.axis[j].normalized() * (0.5 * rods.shaft_length(j));
            if (segment_distance(a0, a1, rods.position[j] - pj, rods.position[j] + pj) < touch) {
              ++cn[i];
              ++cn[j];
            }
          }
        }
      }
    }
  }
  return cn;
}

}  // namespace rodbed::analysis
