// Quantities derived from a case that users check before a run (rodbed info): rod properties,
// contact times, DEM step, fluidised-bed pressure drop and an Ergun estimate of U_mf.
#pragma once

#include <string>
#include <vector>

#include "rodbed/case/case.hpp"

namespace rodbed {

struct SpeciesInfo {
  std::string name;
  long long count = 0;
  double volume = 0, mass = 0, surface_area = 0, equivalent_diameter = 0, sphericity = 0;
  double axial_inertia = 0, transverse_inertia = 0;
  double contact_time_pair = 0, contact_time_wall = 0;  // same-species pair; against a wall
  double damping_pair = 0, damping_wall = 0;            // zeta_n
};

struct CaseInfo {
  std::vector<SpeciesInfo> species;
  double bed_mass = 0;               // kg
  double solids_volume = 0;          // m^3
  double pressure_drop_weight = 0;   // bed weight / area (Pa)
  double pressure_drop_buoyant = 0;  // (weight - buoyancy) / area (Pa)
  double shortest_contact_time = 0;  // s
  double recommended_dem_step = 0;   // t_c / 20 (s)
  double ergun_voidage = 0;          // voidage used for U_mf
  double ergun_umf = 0;              // m/s
  double gas_hydrostatic_head = 0;   // rho_f g H (Pa)
};

CaseInfo compute_case_info(const Case& c);

// The smallest diameter of the case's rod species (m): the length scale of the regime test
// (analysis/window_stats.hpp). Throws InputError when the case lists no species.
[[nodiscard]] double smallest_rod_diameter(const Case& c);

// DEM sub-steps per gas step, time.gas_step / time.dem_step: the one place that computes it.
// Throws InputError naming the case file and time.gas_step when it is not a whole multiple.
[[nodiscard]] int dem_steps_per_gas_step(const Case& c);

// Superficial velocity at which the Ergun pressure drop over a bed of voidage eps carries the
// buoyant weight (Ergun 1952 with d = phi d_e).
double ergun_minimum_fluidisation(double eps, double phi, double d_e, double rho_p, double rho_f,
                                  double mu_f, double g);

}  // namespace rodbed
