#include "rodbed/cfd/gas_settings.hpp"

#include "rodbed/case/gas_models.hpp"

namespace rodbed {

GasSettings GasSettings::from_case(const Case& c) {
  GasSettings s;
  s.density = c.gas.density;
  s.viscosity = c.gas.viscosity;
  s.inlet_velocity = c.gas.inlet_velocity;
  s.cells = c.gas.cells;
  s.domain = c.domain;
  s.wall_condition =
      find_model(wall_conditions(), c.gas.wall_condition, "gas.wall_condition", c.source_file);
  s.outlet_pressure = c.gas.outlet_pressure;
  s.pressure_corrections = c.gas.pressure_corrections;
  s.gravity_on = c.gas.gravity;
  s.gravity = c.gravity;
  s.pressure_method =
      find_model(pressure_methods(), c.gas.pressure_solver, "gas.pressure_solver", c.source_file);
  s.spread = find_model(gas_spreads(), c.gas.over_processes, "gas.over_processes", c.source_file);
  s.solver_tolerance = c.gas.solver_tolerance;
  s.solver_max_iterations = c.gas.solver_max_iterations;
  s.momentum_tolerance = c.gas.momentum_tolerance;
  s.max_cfl = c.gas.max_cfl;
  return s;
}

}  // namespace rodbed
