// The initial packing as the paper makes it (Mahajan et al. 2018, section 6): randomly oriented,
// non-overlapping rods are inserted above the floor, fall under gravity without gas and settle
// until the kinetic energy per rod falls below packing.kinetic_energy_threshold. With
// packing.friction_particle / friction_wall set they fall with that friction, then the case's
// contact friction is restored and they settle again (each phase within packing.max_time).
#pragma once

#include <functional>

#include "rodbed/case/case.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed {

struct PackResult {
  std::size_t rods = 0;
  long long steps = 0;
  double settle_time = 0;           // simulated s of pouring
  double kinetic_per_rod = 0;       // J at the end
  bool settled = false;             // below the threshold before packing.max_time
  double bed_height = 0;            // m, maximum gradient of the solids-fraction profile
  double mean_solids_fraction = 0;  // below the bed height
  double max_overlap_fraction = 0;  // largest overlap / smaller diameter, at the end
  std::size_t rods_outside = 0;     // centres outside the box (must be 0)
};

// Called every few hundred steps with the simulated pouring time and the steps so far.
using PackProgress = std::function<void(double time, long long steps, double kinetic_per_rod)>;

// Called once, after the rods are inserted and before they fall: spreads the bed over the
// processes (every process inserts the same whole bed; sim/state_io.hpp spread_bed).
using PackSpread = std::function<void(DemSystem& dem)>;

// Inserts the case's rods into DEM (which must be empty) and pours them; seed from the case.
// Over several processes (SPREAD given), collective, and the result is the whole bed's on
// every process.
PackResult pack_bed(const Case& c, DemSystem& dem, const PackProgress& progress = {},
                    const PackSpread& spread = {});

// Bed height, mean solids fraction and rods outside of the whole bed by the analysis' own
// method (collective over DEM's processes; gathered and measured on the first, then shared).
void measure_bed(const Case& c, const DemSystem& dem, PackResult& result);

}  // namespace rodbed
