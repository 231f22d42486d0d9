// The typed, validated case: every parameter of a simulation. Filled from a YAML case file by
// load_case() (case_loader.hpp); every key, its unit, default and range is declared once in
// schema.cpp, which also generates docs/case-file.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rodbed/case/contact_models.hpp"
#include "rodbed/case/coupling_models.hpp"
#include "rodbed/case/coupling_presets.hpp"
#include "rodbed/case/gas_models.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

// One rod species. A sphere is a rod whose length equals its diameter.
struct ParticleSpec {
  std::string name = "rod";
  long long count = 0;
  double diameter = 1.5e-3;  // d_p (m)
  double length = 6.0e-3;    // total tip-to-tip length L_p (m)
  double density = 1395.0;   // kg/m^3
};

struct PlaneSpec {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // points into the domain
};

// The model choices are held by name, as the case file gives them; the defaults are taken from
// the registries (contact_models.hpp, coupling_models.hpp) so that each name is written once.
struct ContactSpec {
  std::string model{model_name(contact_models(), ContactModelId::linear_spring_dashpot)};
  double stiffness_normal = 6000.0;          // k_n (N/m)
  double restitution_normal = 0.43;          // e_n
  double restitution_tangential = 0.76;      // e_t (Pournin tangential oscillator)
  double friction_particle = 0.58;           // Coulomb, particle-particle
  double friction_wall = 0.33;               // Coulomb, particle-wall
  double rolling_friction_particle = 0.025;  // mu_roll, particle-particle
  double rolling_friction_wall = 0.025;      // mu_roll, particle-wall
  std::string tangential_lever{model_name(tangential_levers(), TangentialLever::radius)};
  bool clip_normal_force = false;  // forbid attractive dashpot force
  std::string flat_wall_damping{   // docs/model.md section 3.3
                                model_name(flat_wall_dampings(), FlatWallDamping::split)};
};

struct WallSpec {
  bool box = true;                // the six faces of the domain box
  std::vector<PlaneSpec> planes;  // extra planes (e.g. a hopper)
};

struct NeighbourSpec {
  double skin = 0.5e-3;          // m
  double rebalance_above = 1.1;  // busiest process's DEM cost / the mean that re-cuts the bed
};

struct GasSpec {
  bool enabled = true;
  double density = 1.2;         // kg/m^3
  double viscosity = 1.568e-5;  // Pa s
  double inlet_velocity = 2.0;  // superficial U0 (m/s)
  std::array<int, 3> cells{12, 3, 120};
  Vec3 cell_size = Vec3::Zero();  // optional alternative to cells; 0 = from cells
  std::string wall_condition{model_name(wall_conditions(), WallCondition::no_slip)};
  double outlet_pressure = 0.0;  // Pa
  int pressure_corrections = 2;
  bool gravity = true;  // eps rho_f g in the gas momentum equation
  std::string pressure_solver{model_name(pressure_methods(), PressureMethod::automatic)};
  std::string over_processes{model_name(gas_spreads(), GasSpread::automatic)};
  double solver_tolerance = 1e-10;
  int solver_max_iterations = 500;
  double momentum_tolerance = 1e-5;  // GasSettings::momentum_tolerance
  double max_cfl = 0.5;  // only checked (the step is fixed by time.gas_step)
};

struct CouplingSpec {
  bool enabled = true;
  std::string preset{coupling_presets().front().name};  // the paper's first combination
  std::string drag{model_name(drag_laws(), DragLawId::hoelzer_sommerfeld)};
  std::string voidage{model_name(voidage_corrections(), VoidageId::di_felice_ergun)};
  std::string di_felice_log{model_name(log_bases(), LogBase::log10)};
  std::string hoelzer_log{model_name(log_bases(), LogBase::ln)};
  std::string voidage_scaling{model_name(voidage_scalings(), VoidageScaling::consistent)};
  std::string lift{model_name(lift_models(), LiftId::off)};
  std::string torque{model_name(torque_models(), TorqueId::off)};
  double torque_factor = 1.0;  // k_T
  std::string rotational_torque{model_name(rotational_torques(), RotationalTorqueId::off)};
  std::string lift_torque_voidage{model_name(lift_torque_voidages(), LiftTorqueVoidage::drag)};
  bool pressure_gradient_force = true;
  double max_exchange_coefficient = 1e6;  // cap on K_sl (kg/m^3/s)
  // Apply the shape-specific closures (Sanjeevi, Zastawny) to rods of another aspect ratio,
  // with a warning instead of an error (case/closure_shapes.hpp).
  bool allow_shape_mismatch = false;
};

struct TimeSpec {
  double dem_step = 5e-6;      // s
  double gas_step = 1e-4;      // s, a whole multiple of dem_step
  double end = 1.0;            // s, simulated time at which run stops
  double average_start = 0.5;  // s, start of the measuring window
};

struct PackingSpec {
  double insert_solids_fraction = 0.12;     // of the insertion region
  double insert_velocity = 0.0;             // m/s downward at insertion
  double kinetic_energy_threshold = 1e-10;  // J per rod
  double max_time = 4.0;                    // s of simulated pouring before giving up
  double dem_step = 1e-5;                   // s (pouring may use a larger step)
  double reference_height = 0.0;            // m, measured packed height (0 = unknown)
  double friction_particle = -1.0;          // while the rods fall; negative: contact's value
  double friction_wall = -1.0;              // while the rods fall; negative: contact's value
  // True when the rods fall with a friction of their own (then settle with the contact's).
  [[nodiscard]] bool pours_with_own_friction() const {
    return friction_particle >= 0 || friction_wall >= 0;
  }
};

struct OutputSpec {
  double snapshot_interval = 0.05;
  double checkpoint_interval = 0.5;
  double timeseries_interval = 1e-3;
  bool snapshots = true;
  double profile_bin = 1.5e-3;  // m, bin height for the solids-fraction profile (bed height)
};

struct GuardSpec {
  double max_overlap = 0.2;  // fraction of the smaller diameter
  int check_interval = 100;  // DEM steps
};

struct Case {
  std::string source_file;  // where it came from (for messages)
  std::string name = "case";
  std::uint64_t seed = 1;
  int threads = 0;                      // 0 = OpenMP default
  Vec3 domain = Vec3(0.1, 0.014, 1.0);  // x (width), y (depth), z (height), m; origin at a corner
  Vec3 gravity = Vec3(0, 0, -9.81);
  std::vector<ParticleSpec> particles;
  ContactSpec contact;
  WallSpec walls;
  NeighbourSpec neighbour;
  GasSpec gas;
  CouplingSpec coupling;
  TimeSpec time;
  PackingSpec packing;
  OutputSpec output;
  GuardSpec guards;
  std::string initial_state;  // checkpoint to start from ("" = pack first / empty)
  // Filled by the loader, not a key: what the program should warn about once (e.g. a
  // shape-specific closure applied to another shape by coupling.allow_shape_mismatch).
  std::vector<std::string> warnings;

  [[nodiscard]] long long total_particles() const;
  [[nodiscard]] Vec3 gas_cell_size() const;
};

}  // namespace rodbed
