// Everything the gas solver needs, taken from a case (gas.*, domain.size, gravity) so that the
// solver itself does not depend on the case file layout and tests can set it up directly.
#pragma once

#include <array>

#include "rodbed/case/case.hpp"
#include "rodbed/case/gas_models.hpp"
#include "rodbed/cfd/pressure_solver.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

struct GasSettings {
  double density = 1.2;         // rho_f (kg/m^3)
  double viscosity = 1.568e-5;  // mu_f (Pa s)
  double inlet_velocity = 2.0;  // superficial U0 = eps u_z at the bottom (m/s)
  std::array<int, 3> cells{12, 3, 120};
  Vec3 domain = Vec3(0.1, 0.014, 1.0);  // box [0, Lx] x [0, Ly] x [0, Lz] (m)
  WallCondition wall_condition = WallCondition::no_slip;
  double outlet_pressure = 0.0;  // Pa, fixed at the top plane z = Lz
  int pressure_corrections = 2;  // PISO corrector steps
  bool gravity_on = true;        // eps rho_f g in the momentum equation
  Vec3 gravity = Vec3(0, 0, -9.81);
  PressureMethod pressure_method = PressureMethod::automatic;
  GasSpread spread = GasSpread::automatic;  // under mpirun: cut or whole (sim/gas_setup.hpp)
  double solver_tolerance = 1e-10;          // relative residual of the pressure solve
  int solver_max_iterations = 500;
  double max_cfl = 0.5;  // reported against, not enforced: the gas step is fixed
  // The momentum predictor is solved by red-black Gauss-Seidel sweeps; the system is strongly
  // diagonally dominant at the gas steps used here, so a few sweeps suffice: two sweeps leave a
  // relative residual of 1e-7-1e-5 on the paper's grid, four 1e-13-1e-11. The predicted
  // velocity is only the PISO correctors' start (they impose the mass balance exactly), and an
  // error of 1e-5 of it is far below the step's splitting error; 1e-9 took four sweeps every
  // step (BENCHMARKS.md: the pressure drop and bed height unchanged within their standard errors).
  double momentum_tolerance = 1e-5;  // relative residual
  int momentum_max_sweeps = 200;

  static GasSettings from_case(const Case& c);
};

}  // namespace rodbed
