// The fluidised columns of the coupling's momentum-balance tests (test_coupling_fluidised_bed.cpp
// in one process, tests/mpi/test_distributed_column.cpp over processes): the case, the rods'
// starting lattice, and a column run with every term of the gas's and the rods' momentum
// balances measured on its own. Over several processes (run_column's SPREAD) the rods are spread
// and the rods' sums (momentum, gas force, wall impulse) are taken over all processes.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "rodbed/sim/state_io.hpp"
#include "test_coupling_support.hpp"

namespace rodbed::column_test {

using coupling_test::orient;
using coupling_test::Rig;

inline Case bed_case(double u0, double width = 0.05, double height = 0.3) {
  Case c = coupling_test::small_rod_case();
  c.domain = Vec3(width, 0.014, height);
  const double cell = 0.05 / 6;  // the paper's 8.33 mm
  c.gas.cells = {static_cast<int>(std::lround(width / cell)), 3,
                 static_cast<int>(std::lround(height / cell))};
  c.gas.inlet_velocity = u0;
  c.coupling.preset = "HDF";
  c.coupling.drag = "hoelzer_sommerfeld";
  c.coupling.voidage = "di_felice_ergun";
  c.contact.stiffness_normal = 600;
  c.time.dem_step = 1.5e-5;
  c.time.gas_step = 3e-4;
  return c;
}

inline double env_double(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}
inline int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}

// Rods lying in a loose lattice (solids fraction about 0.3), orientations slightly randomised
// (RODBED_BED_SEED draws another realisation).
inline void place_rods(Rig& rig, int count) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(env_int("RODBED_BED_SEED", 5)));
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  auto& ps = rig.dem->particles();
  int id = 0;
  const int per_row = static_cast<int>((rig.c.domain.x() - 0.007) / 0.0065) + 1;
  for (int layer = 0; id < count; ++layer)
    for (int b = 0; b < 6 && id < count; ++b)
      for (int a = 0; a < per_row && id < count; ++a) {
        const Vec3 axis(1, jitter(rng), jitter(rng));
        ps.add(id++, 0, Vec3(0.0035 + 0.0065 * a, 0.0017 + 0.00213 * b, 0.002 + 0.0021 * layer),
               orient(axis));
      }
}

struct ColumnResult {
  double pressure_drop = 0;   // mean GasSolver::pressure_drop() over the window (Pa)
  double standard_error = 0;  // of that mean, from the batch means (Pa)
  double momentum_flux = 0;   // mean net gas momentum flux into the box, in - out, per area (Pa)
  double gas_force = 0;       // mean vertical gas force on the rods per area, less buoyancy (Pa)
  double pressure_discretisation = 0;  // gas-side minus rods-side -V_p grad p and buoyancy (Pa)
  double gas_side_residual = 0;  // mean dP + flux - force - discretisation - gas momentum change
  double gas_side_error = 0;     // its standard error from the batches (Pa)
  double walls = 0;              // what the walls and plate carried per area, at the contacts (Pa)
  double momentum = 0;           // the rods' momentum change over the window per time and area (Pa)
  double weight = 0;             // buoyant weight per area (Pa)
  double balance_residual = 0;   // mean gas force + walls - momentum change - weight (Pa)
  double balance_error = 0;      // its standard error from the batches (Pa)
  std::size_t batches = 0;
};

// Two-sided 99 % quantile of Student's t with dof degrees of freedom: the half-width of a 99 %
// confidence interval of a mean of dof + 1 batch means, in standard errors.
inline double t99(std::size_t dof) {
  static const double table[] = {63.657, 9.925, 5.841, 4.604, 4.032, 3.707, 3.499, 3.355,
                                 3.250,  3.169, 3.106, 3.055, 3.012, 2.977, 2.947};
  if (dof == 0) return 1e300;
  return dof <= 15 ? table[dof - 1] : 2.9;
}

struct MeanAndError {
  double mean = 0, error = 0;
};
inline MeanAndError batch_statistics(const std::vector<double>& batch_means) {
  const double nb = static_cast<double>(batch_means.size());
  MeanAndError out;
  for (double b : batch_means) out.mean += b / nb;
  double var = 0;
  for (double b : batch_means) var += (b - out.mean) * (b - out.mean);
  out.error = std::sqrt(var / (nb * (nb - 1)));
  return out;
}

// The z momentum the gas carries into the box per area: in at the inlet with the interstitial
// velocity U0 / eps of the inlet faces, out at the outlet faces where it leaves (gas coming back
// in at the outlet brings none; docs/model.md section 12). It is the momentum the gas gains
// accelerating into the bed, which the pressure drop need not supply.
inline double momentum_flux_per_area(const GasSolver& gas, double density) {
  const Grid& g = gas.fields().grid;
  const double face = g.cell_volume() / (g.length.z() / g.n[2]);
  double flux = 0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const double in = gas.face_volume_flux(2, i, j, 0);
      flux += density * in * in / (gas.face_voidage(2, i, j, 0) * face);
      const double out = gas.face_volume_flux(2, i, j, g.n[2]);
      if (out > 0) flux -= density * out * out / (gas.face_voidage(2, i, j, g.n[2]) * face);
    }
  return flux / (face * g.n[0] * g.n[1]);
}

// The pressure force on the solids as the gas's z momentum equations see it, per area: the part
// (1 - eps_f) of -V dp / h on every z face (the outlet face sees p_out half a cell up).
inline double solids_pressure_force_per_area(const GasSolver& gas, double outlet_pressure) {
  const GasFields& f = gas.fields();
  const Grid& g = f.grid;
  const double hz = g.length.z() / g.n[2];
  double force = 0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i)
      for (int k = 1; k <= g.n[2]; ++k) {
        const double lo = f.pressure[g.index(i, j, k - 1)];
        const double dp =
            k < g.n[2] ? f.pressure[g.index(i, j, k)] - lo : 2.0 * (outlet_pressure - lo);
        force -= (1.0 - gas.face_voidage(2, i, j, k)) * g.cell_volume() * dp / hz;
      }
  return force / (g.length.x() * g.length.y());
}

// The gas's z momentum: rho eps_f w V summed over the z faces above the inlet, each face's
// control volume one cell (docs/model.md section 12); eps_f w A is the face's volume flux.
inline double gas_momentum_z(const GasSolver& gas, double density) {
  const Grid& g = gas.fields().grid;
  const double hz = g.length.z() / g.n[2];
  double p = 0;
  for (int k = 1; k <= g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) p += density * gas.face_volume_flux(2, i, j, k) * hz;
  return p;
}

// The solids volume as the gas's z momentum equations weigh the gas: (1 - eps_f) over each z
// face's control volume (the first face's reaches down to the inlet: 1.5 cells; the outlet
// face's is a whole cell, docs/model.md section 12). The gas's weight the pressure drop leaves
// out over the solids is this times rho g, the rods' buoyancy their own volume times rho g.
inline double solids_volume_by_faces(const GasSolver& gas) {
  const Grid& g = gas.fields().grid;
  double v = 0;
  for (int k = 1; k <= g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        v += (k == 1 ? 1.5 : 1.0) * (1.0 - gas.face_voidage(2, i, j, k)) * g.cell_volume();
  return v;
}

// A column fluidised from rest; averages over [t_start, t_end] in batches of `batch` seconds.
// With SPREAD, the rods are spread over its processes (every process places them all, then keeps
// its block) and the rods' sums are over all of them.
inline ColumnResult run_column(const Case& c, int rods, double t_start, double t_end, double batch,
                               const Communicator* spread = nullptr) {
  Rig rig(c);
  place_rods(rig, rods);
  if (spread != nullptr) spread_bed(c, *rig.dem, *spread);
  rig.start();
  const auto& ps = rig.dem->particles();
  const Communicator& comm = rig.dem->communicator();
  const auto wall_impulse_z = [&] { return comm.sum(rig.dem->wall_impulse().z()); };
  const RodShape& s = ps.shapes[0];
  const double area = c.domain.x() * c.domain.y();
  const double gas_weight = rods * s.volume * c.gas.density * 9.81 / area;  // buoyancy
  ColumnResult out;
  out.weight = rods * s.mass * 9.81 / area - gas_weight;
  const auto momentum_z = [&] {
    double p = 0;
    for (std::size_t i = 0; i < ps.n_owned; ++i) p += s.mass * ps.velocity[i].z();
    return comm.sum(p);
  };
  // Per batch: the means of the per-step quantities, and the walls' impulse and the rods'
  // momentum at its ends, so that each batch gives its own momentum balance.
  struct Sums {
    double dp = 0, flux = 0, fluid = 0, discretisation = 0, n = 0;
    double t0 = 0, p0 = 0, walls0 = 0, gas0 = 0;
  };
  std::vector<double> dp_batches, gas_side_batches, balance_batches;
  Sums all, now;
  bool started = false;
  double t_first = 0, p_first = 0, walls_first = 0, t_last = 0;
  const auto close_batch = [&](double t) {
    const double span = t - now.t0;
    const double walls = (wall_impulse_z() - now.walls0) / span / area;
    const double momentum = (momentum_z() - now.p0) / span / area;
    dp_batches.push_back(now.dp / now.n);
    const double gas_momentum = (gas_momentum_z(*rig.gas, c.gas.density) - now.gas0) / span / area;
    gas_side_batches.push_back((now.dp + now.flux - now.fluid - now.discretisation) / now.n -
                               gas_momentum);
    balance_batches.push_back(now.fluid / now.n + walls - momentum - out.weight);
    now = Sums{};
    now.t0 = t;
    now.p0 = momentum_z();
    now.walls0 = wall_impulse_z();
    now.gas0 = gas_momentum_z(*rig.gas, c.gas.density);
  };
  while (rig.coupler->time() < t_end) {
    rig.coupler->step();
    const CouplingReport& r = rig.coupler->last_report();
    EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(),
              1e-12 * (r.drag.norm() + r.lift.norm() + 1e-30));
    if (r.time < t_start) continue;
    if (!started) {
      // the window starts after this step; its first sample is the next step's
      started = true;
      t_first = r.time;
      p_first = momentum_z();
      walls_first = wall_impulse_z();
      now.t0 = t_first;
      now.p0 = p_first;
      now.walls0 = walls_first;
      now.gas0 = gas_momentum_z(*rig.gas, c.gas.density);
      continue;
    }
    // After a step, the rods' fluid force is the one they felt over its DEM sub-steps, made
    // from the gas state its gas solve left: the state dP, the flux and the discretisation use.
    const double dp = rig.gas->pressure_drop();
    const double flux = momentum_flux_per_area(*rig.gas, c.gas.density);
    double fluid = 0;  // gas force on all rods (drag + lift + pressure gradient), z
    for (std::size_t i = 0; i < ps.n_owned; ++i) fluid += ps.fluid_force[i].z();
    fluid = comm.sum(fluid) / area - gas_weight;
    // gas-side minus rods-side -V_p grad p, and gas weight over the solids minus buoyancy
    const double discretisation =
        solids_pressure_force_per_area(*rig.gas, c.gas.outlet_pressure) -
        r.pressure_gradient_force.z() / area +
        c.gas.density * 9.81 * (solids_volume_by_faces(*rig.gas) - rods * s.volume) / area;
    for (Sums* x : {&all, &now}) {
      x->dp += dp;
      x->flux += flux;
      x->fluid += fluid;
      x->discretisation += discretisation;
      x->n += 1;
    }
    t_last = r.time;
    if (r.time >= t_first + batch * static_cast<double>(dp_batches.size() + 1) - 1e-9)
      close_batch(r.time);
  }
  const double window = t_last - t_first;
  out.pressure_drop = all.dp / all.n;
  out.momentum_flux = all.flux / all.n;
  out.gas_force = all.fluid / all.n;
  out.pressure_discretisation = all.discretisation / all.n;
  out.walls = (wall_impulse_z() - walls_first) / window / area;
  out.momentum = (momentum_z() - p_first) / window / area;
  out.standard_error = batch_statistics(dp_batches).error;
  const MeanAndError gas_side = batch_statistics(gas_side_batches);
  const MeanAndError balance = batch_statistics(balance_batches);
  out.gas_side_residual = gas_side.mean;
  out.gas_side_error = gas_side.error;
  out.balance_residual = balance.mean;
  out.balance_error = balance.error;
  out.batches = dp_batches.size();
  if (comm.is_root())
    std::printf(
        "column %d rods, U0 %.2f m/s, %.3f x %.3f x %.3f m, window %.1f-%.1f s (%zu batches of "
        "%.2f s): dP %.2f +- %.2f Pa, gas momentum flux in - out %.2f Pa, gas force on rods / A "
        "%.2f Pa, -V_p grad p and buoyancy discretisation %.3f Pa, gas side dP + flux - force - "
        "discretisation "
        "- gas momentum change %.4f +- %.4f Pa; walls and plate %.2f Pa (%.2f %%), momentum change "
        "%.2f Pa, buoyant "
        "weight %.2f Pa, gas force + walls - momentum - weight %.3f +- %.3f Pa (dP %+.2f %% of "
        "the weight)\n",
        rods, c.gas.inlet_velocity, c.domain.x(), c.domain.y(), c.domain.z(), t_start, t_end,
        out.batches, batch, out.pressure_drop, out.standard_error, out.momentum_flux, out.gas_force,
        out.pressure_discretisation, out.gas_side_residual, out.gas_side_error, out.walls,
        100 * out.walls / out.weight, out.momentum, out.weight, out.balance_residual,
        out.balance_error, 100 * (out.pressure_drop / out.weight - 1));
  return out;
}

// The momentum balances over the window, each term measured on its own.
// Rods: the gas force on them plus what the walls and the plate carry, less their momentum
// change, is their buoyant weight (Newton's second law, exact up to the time integration).
// Gas side (free-slip gas walls only: no-slip walls take a shear the test does not measure): the
// inlet pressure drop plus the momentum the gas carries in equals the gas force on the rods
// (exact exchange, section 12 of docs/model.md) plus the difference between the gas's and the
// rods' discretisation of -V_p grad p and of the buoyancy, plus the gas's own momentum change
// (each batch's, from the face fluxes). What is left is the upwind convection's own balance,
// which sums to the inlet-minus-outlet flux only up to the continuity error times the
// velocity, and the viscous normal stress at the inlet and outlet: 7e-5 of the weight in the CI
// column (0.014 Pa, 3 standard errors), allowed 2e-4 of the weight on top of the statistical
// interval. Tolerances: 99 % confidence intervals of the window means from their batch means
// (Student's t); each batch's own balance cancels the bed's fluctuations, so the intervals are
// far tighter than the pressure drop's own error.
inline void expect_column_balance(const ColumnResult& r, bool free_slip_gas_walls) {
  const double k = t99(r.batches - 1);
  EXPECT_NEAR(r.balance_residual, 0.0, k * r.balance_error);
  if (free_slip_gas_walls) {
    EXPECT_NEAR(r.gas_side_residual, 0.0, k * r.gas_side_error + 2e-4 * r.weight);
  }
  // the -V_p grad p and buoyancy of the rods and of the gas differ by the interpolation only
  EXPECT_LT(std::abs(r.pressure_discretisation), 0.01 * r.weight);
}

// The gas's shear on no-slip side walls per bed area, estimated as laminar shear of the
// superficial velocity across the half cell next to each wall, mu U0 / (h / 2), over the four
// walls' area. The velocity next to the walls is not resolved (one cell), so the estimate is good
// to tens of per cent: at 656bcaf it was 1.04 Pa for the slow column, which measured 1.04 Pa.
inline double wall_shear_estimate(const Case& c) {
  const double mu = c.gas.viscosity, u0 = c.gas.inlet_velocity;
  const double w = c.domain.x(), d = c.domain.y(), h = c.domain.z();
  const double hx = w / c.gas.cells[0], hy = d / c.gas.cells[1];
  const double x_walls = 2 * d * h * mu * u0 / (hx / 2);  // N
  const double y_walls = 2 * w * h * mu * u0 / (hy / 2);
  return (x_walls + y_walls) / (w * d);
}

// The slow column's claims (FluidisedBedCarriesItsWeight, in one process and over processes):
// the rods' and the gas's balances, then the pressure drop carries the buoyant weight less what
// the walls and the plate carry (measured at the contacts), less the momentum the gas brings in,
// plus the gas's shear on the no-slip walls (estimated, good to tens of per cent), within the
// 99 % interval; and the walls carry part of the weight, not most of it.
inline void expect_slow_column_carries_its_weight(const Case& c, const ColumnResult& r,
                                                  bool print) {
  expect_column_balance(r, false);
  const double k = t99(r.batches - 1);
  const double shear = wall_shear_estimate(c);
  // the gas side's balance leaves the wall shear, which the test does not measure
  EXPECT_NEAR(r.gas_side_residual, shear, k * r.gas_side_error + 0.5 * shear);
  const double expected =
      r.weight - r.walls + r.momentum - r.momentum_flux + r.pressure_discretisation + shear;
  if (print)
    std::printf(
        "slow column: dP %.2f Pa, expected %.2f Pa (weight %.2f - walls %.2f + momentum "
        "change %.2f - gas momentum flux %.2f + discretisation %.2f + wall shear %.2f)\n",
        r.pressure_drop, expected, r.weight, r.walls, r.momentum, r.momentum_flux,
        r.pressure_discretisation, shear);
  EXPECT_NEAR(r.pressure_drop, expected, k * r.standard_error + 0.5 * shear);
  EXPECT_GT(r.walls, 0.0);
  EXPECT_LT(r.walls, 0.1 * r.weight);
}

}  // namespace rodbed::column_test
