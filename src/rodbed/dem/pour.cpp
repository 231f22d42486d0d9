#include "rodbed/dem/pour.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "rodbed/core/constants.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

namespace {

// Uniformly distributed rotation (Shoemake 1992, uniform random quaternion).
Quat random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Quat(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3),
              b * std::cos(2 * kPi * u3))
      .normalized();
}

bool fits_walls(const Vec3& r, const Vec3& p, const RodShape& s, const std::vector<Wall>& walls) {
  const double h = s.half_shaft();
  for (const auto& w : walls)
    for (double t : {-h, h})
      if ((r + t * p - w.point).dot(w.normal) < s.radius * 1.05) return false;
  return true;
}

}  // namespace

std::size_t insert_on_lattice(DemSystem& dem, const Case& c, std::uint64_t seed) {
  ParticleStore& ps = dem.particles();
  std::mt19937_64 rng(seed);
  std::vector<std::int32_t> species;
  double volume = 0, reach = 0, margin = 0;
  for (std::size_t s = 0; s < c.particles.size(); ++s) {
    for (long long k = 0; k < c.particles[s].count; ++k)
      species.push_back(static_cast<std::int32_t>(s));
    volume += double(c.particles[s].count) * ps.shapes[s].volume;
    reach = std::max(reach, ps.shapes[s].total_length());
    margin = std::max(margin, ps.shapes[s].radius);
  }
  if (species.empty()) return 0;
  std::shuffle(species.begin(), species.end(), rng);
  const double spacing =
      std::cbrt(volume / double(species.size()) / c.packing.insert_solids_fraction);
  const Vec3 lo = Vec3::Constant(margin * 1.1);
  const Vec3 hi = c.domain - lo;
  const int nx = std::max(1, static_cast<int>((hi[0] - lo[0]) / spacing));
  const int ny = std::max(1, static_cast<int>((hi[1] - lo[1]) / spacing));
  const double sx = (hi[0] - lo[0]) / nx, sy = (hi[1] - lo[1]) / ny;
  const Vec3 down = c.gravity.norm() > 0 ? Vec3(c.gravity.normalized()) : Vec3(-Vec3::UnitZ());
  const Vec3 v0 = c.packing.insert_velocity * down;
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);

  ps.reserve(ps.size() + species.size());
  std::size_t next = 0;
  std::int64_t gid = ps.id.empty() ? 0 : *std::max_element(ps.id.begin(), ps.id.end()) + 1;
  const std::size_t first = ps.size();
  for (int layer = 0; next < species.size(); ++layer) {
    const double z = lo[2] + (layer + 0.5) * spacing;
    if (z > hi[2])
      throw RunError("pouring: " + std::to_string(species.size() - next) +
                     " rods do not fit the box at packing.insert_solids_fraction = " +
                     std::to_string(c.packing.insert_solids_fraction));
    for (int iy = 0; iy < ny && next < species.size(); ++iy)
      for (int ix = 0; ix < nx && next < species.size(); ++ix) {
        const RodShape& s = ps.shapes[species[next]];
        const Vec3 r(lo[0] + (ix + 0.5 + jitter(rng)) * sx, lo[1] + (iy + 0.5 + jitter(rng)) * sy,
                     z + jitter(rng) * spacing);
        for (int attempt = 0; attempt < 200; ++attempt) {
          const Quat q = random_rotation(rng);
          const Vec3 p = q * Vec3::UnitY();
          if (!fits_walls(r, p, s, dem.walls())) continue;
          bool free = true;
          // Only rods of this and the previous two layers can be within reach.
          for (std::size_t j = ps.size(); j-- > first && free;) {
            if ((ps.position[j] - r).squaredNorm() > reach * reach) {
              if (r[2] - ps.position[j][2] > 2.5 * spacing + reach) break;
              continue;
            }
            const RodShape& sj = ps.shapes[ps.shape[j]];
            const auto cp =
                closest_points(r, p, s.half_shaft(), ps.position[j], ps.axis[j], sj.half_shaft());
            if (cp.distance < 1.02 * (s.radius + sj.radius)) free = false;
          }
          if (!free) continue;
          ps.add(gid++, species[next], r, q, v0);
          ++next;
          break;
        }
      }
  }
  dem.rebuild_neighbours();
  return species.size();
}

std::size_t count_outside_box(const ParticleStore& ps, const Vec3& domain) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double h = ps.shapes[ps.shape[i]].half_shaft();
    for (double t : {-h, h}) {
      const Vec3 cap = ps.position[i] + t * ps.axis[i];
      if ((cap.array() < 0).any() || (cap.array() > domain.array()).any()) {
        ++out;
        break;
      }
    }
  }
  return out;
}

SettleResult settle(DemSystem& dem, double dt, double ke_threshold, double min_time,
                    double max_time,
                    const std::function<void(long long steps, double ke_per_rod)>& report) {
  constexpr int kCheckEvery = 200;
  SettleResult res;
  const double start = dem.time();
  // the whole bed's count: stats() sums the energies over the processes
  const double n = std::max<double>(1.0, double(dem.communicator().sum(dem.particles().n_owned)));
  while (dem.time() - start < max_time) {
    for (int k = 0; k < kCheckEvery; ++k) dem.step(dt);
    res.steps += kCheckEvery;
    const DemStats st = dem.stats();
    res.kinetic_per_rod = (st.kinetic_translational + st.kinetic_rotational) / n;
    if (report) report(res.steps, res.kinetic_per_rod);
    if (dem.time() - start > min_time && res.kinetic_per_rod < ke_threshold) {
      res.settled = true;
      break;
    }
  }
  return res;
}

PourResult pour_and_settle(DemSystem& dem, const Case& c, std::uint64_t seed, double ke_threshold,
                           double max_time) {
  PourResult res;
  res.inserted = insert_on_lattice(dem, c, seed);
  const double start = dem.time();
  const SettleResult sr = settle(dem, c.packing.dem_step, ke_threshold, 0.05, max_time);
  res.steps = sr.steps;
  res.kinetic_per_rod = sr.kinetic_per_rod;
  res.settled = sr.settled;
  res.settle_time = dem.time() - start;
  res.max_overlap_fraction = dem.stats().max_overlap_fraction;
  res.outside = count_outside_box(dem.particles(), c.domain);
  return res;
}

}  // namespace rodbed
