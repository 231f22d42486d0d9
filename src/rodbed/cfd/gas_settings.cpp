#include "rodbed/cfd/gas_settings.hpp"

#include "rodbed/core/error.hpp"

namespace rodbed {

GasSettings GasSettings::from_case(const Case& c) {
  GasSettings s;
  s.density = c.gas.density;
  s.viscosity = c.gas.viscosity;
  s.inlet_velocity = c.gas.inlet_velocity;
  s.cells = c.gas.cells;
  s.domain = c.domain;
  if (c.gas.wall_condition == "no_slip") {
    s.wall_condition = WallCondition::no_slip;
  } else if (c.gas.wall_condition == "free_slip") {
    s.wall_condition = WallCondition::free_slip;
  } else {
    throw InputError(
        c.source_file, "gas.wall_condition",
        "unknown wall condition '" + c.gas.wall_condition + "' (expected no_slip or free_slip)");
  }
  s.outlet_pressure = c.gas.outlet_pressure;
  s.pressure_corrections = c.gas.pressure_corrections;
  s.gravity_on = c.gas.gravity;
  s.gravity = c.gravity;
  if (c.gas.pressure_solver == "auto") {
    s.pressure_method = PressureMethod::automatic;
  } else if (c.gas.pressure_solver == "direct") {
    s.pressure_method = PressureMethod::direct;
  } else if (c.gas.pressure_solver == "multigrid") {
    s.pressure_method = PressureMethod::multigrid;
  } else {
    throw InputError(c.source_file, "gas.pressure_solver",
                     "unknown pressure solver '" + c.gas.pressure_solver +
                         "' (expected auto, direct or multigrid)");
  }
  s.solver_tolerance = c.gas.solver_tolerance;
  s.solver_max_iterations = c.gas.solver_max_iterations;
  s.max_cfl = c.gas.max_cfl;
  return s;
}

}  // namespace rodbed
