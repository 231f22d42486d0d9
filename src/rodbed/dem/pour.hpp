// A simple pouring routine: rods are placed at random orientations on a lattice (rejecting
// orientations that would overlap a wall or an earlier rod) in the lower part of the box, then
// fall and settle under gravity until their mean kinetic energy drops below a threshold.
#pragma once

#include <cstdint>
#include <functional>

#include "rodbed/case/case.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed {

struct PourResult {
  std::size_t inserted = 0;
  long long steps = 0;
  double settle_time = 0;           // simulated s
  double kinetic_per_rod = 0;       // J, at the end
  bool settled = false;             // below the threshold before max_time
  double max_overlap_fraction = 0;  // of the smaller diameter, at the end
  std::size_t outside = 0;          // rods with a cap centre outside the domain box
};

// Rods with a cap centre outside [0, domain] (lost through a wall).
std::size_t count_outside_box(const ParticleStore& ps, const Vec3& domain);

// Inserts c.particles[*].count rods (global IDs 0..N-1, species shuffled) at lattice spacing
// (V_rod / packing.insert_solids_fraction)^(1/3). Throws RunError if they do not fit the box.
std::size_t insert_on_lattice(DemSystem& dem, const Case& c, std::uint64_t seed);

// Result of settle(): steps taken, the final kinetic energy per rod, whether it fell below the
// threshold.
struct SettleResult {
  long long steps = 0;
  double kinetic_per_rod = 0;
  bool settled = false;
};

// DEM steps of dt until the kinetic energy per rod is below ke_threshold (checked every 200
// steps, after at least min_time) or max_time has passed; `report` sees each check.
SettleResult settle(DemSystem& dem, double dt, double ke_threshold, double min_time,
                    double max_time,
                    const std::function<void(long long steps, double ke_per_rod)>& report = {});

// insert_on_lattice, then DEM steps of packing.dem_step until the kinetic energy per rod is
// below ke_threshold (checked every 200 steps, after at least 0.05 s) or max_time has passed.
PourResult pour_and_settle(DemSystem& dem, const Case& c, std::uint64_t seed, double ke_threshold,
                           double max_time);

}  // namespace rodbed
