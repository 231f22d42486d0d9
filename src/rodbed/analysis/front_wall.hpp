// The rods a camera sees through the front wall (y = 0): close to it and nearly parallel to it,
// with their orientation angle in the wall plane (Mahajan et al. 2018, section 7.4, Eq. 33;
// thresholds as chosen in docs/model.md section 17, the seed gives none).
#pragma once

#include <vector>

#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

struct FrontWallCriteria {
  double max_distance_diameters = 1.0;  // centre within this many d_p of the wall y = 0
  double max_tilt_deg = 15.0;           // |p . n_wall| < sin(max_tilt): axis near the wall plane
};

struct FrontWallRod {
  std::size_t index = 0;  // in the view
  double x = 0, z = 0;    // centre in the wall plane (m)
  double alpha_deg = 0;   // see orientation_angle_deg
  double vz = 0;          // vertical velocity (0 if the view has none)
};

// The axis projected on the x-z plane, measured from the vertical: alpha = atan(p_x / p_z) in
// [-90, 90] deg; 0 = upright, +-90 = lying; positive when the upper end leans towards +x.
// Independent of the sign of the axis. A rod normal to the wall (p_x = p_z = 0) gives 0.
double orientation_angle_deg(const Vec3& axis);

std::vector<FrontWallRod> front_wall_rods(const RodView& rods,
                                          const FrontWallCriteria& criteria = {});

}  // namespace rodbed::analysis
