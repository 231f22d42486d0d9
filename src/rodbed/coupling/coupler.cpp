#include "rodbed/coupling/coupler.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/core/error.hpp"
#include "rodbed/core/stopwatch.hpp"

namespace rodbed {

Coupler::Coupler(const Case& c, DemSystem& dem, GasSolver& gas)
    : dem_(dem),
      gas_(gas),
      model_(RodFluidModel::from_case(c.coupling, c.gas)),
      voidage_(dem.particles().shapes),
      coupled_(c.coupling.enabled && c.gas.enabled),
      gas_on_(c.gas.enabled),
      pressure_force_(c.coupling.pressure_gradient_force),
      gas_gravity_(c.gas.gravity),
      max_k_(c.coupling.max_exchange_coefficient),
      gas_dt_(c.time.gas_step),
      dem_dt_(c.time.dem_step),
      gravity_(c.gravity),
      gas_density_(c.gas.density) {
  const double ratio = gas_dt_ / dem_dt_;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6 * ratio)
    throw InputError(c.source_file, "time.gas_step", "must be a whole multiple of time.dem_step");
  for (const RodShape& s : dem.particles().shapes)
    shapes_.push_back(DragShape::of_rod(s.radius, s.shaft_length));
  update_void_fraction();
}

void Coupler::update_void_fraction() {
  GasFields& f = gas_.fields();
  voidage_.deposit(dem_.particles(), f);
  f.voidage_old = f.voidage;
}

void Coupler::step() {
  exchange();
  Stopwatch clock;
  for (int s = 0; s < substeps_; ++s) dem_.step(dem_dt_);
  report_.dem_seconds = clock.lap();
  report_.time = dem_.time();
}

// A fresh report that keeps the capacity of the gas report's vectors (no allocation per step).
void Coupler::reset_report() {
  GasStepReport gas = std::move(report_.gas);
  report_ = CouplingReport{};
  report_.gas = std::move(gas);
}

void Coupler::exchange() {
  ParticleStore& ps = dem_.particles();
  GasFields& f = gas_.fields();
  const std::size_t n = ps.n_owned;
  reset_report();
  if (!gas_on_) {
    for (std::size_t i = 0; i < n; ++i) ps.fluid_force[i] = ps.fluid_torque[i] = Vec3::Zero();
    return;
  }
  Stopwatch clock;
  voidage_.deposit(ps, f);
  report_.solids_volume_grid = voidage_.total_solids_volume();
  for (std::size_t i = 0; i < n; ++i)
    report_.solids_volume_rods += ps.shapes[static_cast<std::size_t>(ps.shape[i])].volume;
  report_.min_voidage = *std::min_element(f.voidage.begin(), f.voidage.end());
  report_.deposition_seconds = clock.lap();

  const Grid& g = f.grid;
  std::vector<Vec3>& u_before = u_before_;
  u_before.resize(g.cells());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) u_before[g.index(i, j, k)] = f.cell_velocity(i, j, k);

  if (coupled_) {
    compute_rod_forces(u_before);
    const double vc = g.cell_volume();
    for (std::size_t c = 0; c < g.cells(); ++c) {
      const double slip = (u_before[c] - f.solids_velocity[c]).norm();
      const double fd = cell_drag_[c].norm();
      // CFDEM implicitCouple: K = |sum F_d| / (V |u_f - u_s|), capped (kg/m^3/s).
      double k = 0;
      if (fd > 0) k = fd >= max_k_ * vc * slip ? max_k_ : fd / (vc * slip);
      if (fd > 0 && k == max_k_) ++report_.capped_cells;
      f.exchange_coefficient[c] = k;
      // The gas feels -K (u_f - u_s) + explicit; at the present u_f this is -(F_d + F_L) / V.
      f.explicit_source[c] =
          -(cell_drag_[c] + cell_lift_[c]) / vc + k * (u_before[c] - f.solids_velocity[c]);
    }
  } else {
    std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), 0.0);
    std::fill(f.explicit_source.begin(), f.explicit_source.end(), Vec3::Zero());
  }

  report_.forces_seconds = clock.lap();

  gas_.step(gas_dt_);
  report_.gas = gas_.last_report();
  clock.lap();
  f.voidage_old = f.voidage;

  if (coupled_) {
    apply_after_gas_step(u_before);
  } else {
    for (std::size_t i = 0; i < n; ++i) ps.fluid_force[i] = ps.fluid_torque[i] = Vec3::Zero();
  }
  report_.interpolation_seconds = clock.lap();
}

Vec3 Coupler::sampled_gas_velocity(std::size_t i) const {
  const GasFields& f = gas_.fields();
  const Grid& g = f.grid;
  Vec3 uf = Vec3::Zero();
  for (int k = 0; k < kSatellites; ++k) {
    if (sampling_ == GasSampling::cell) {
      const std::size_t c = voidage_.cell(i, k);
      const int nx = g.n[0], ny = g.n[1];
      const int ci = static_cast<int>(c % static_cast<std::size_t>(nx));
      const int cj =
          static_cast<int>((c / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
      const int ck = static_cast<int>(c / static_cast<std::size_t>(nx * ny));
      uf += f.cell_velocity(ci, cj, ck);
    } else {
      uf += gas_.velocity_at(voidage_.position(i, k));
    }
  }
  return uf / kSatellites;
}

void Coupler::compute_rod_forces(const std::vector<Vec3>& cell_velocity) {
  const ParticleStore& ps = dem_.particles();
  const GasFields& f = gas_.fields();
  const std::size_t n = ps.n_owned;
  rod_.resize(n);
  const auto ni = static_cast<long long>(n);
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    // Gas velocity and voidage at the rod: mean over its satellites, of the values of the cells
    // they lie in (the weights of the void fraction and of the exchange) or of the trilinear
    // interpolants.
    Vec3 uf = Vec3::Zero();
    double eps = 0;
    for (int k = 0; k < kSatellites; ++k) {
      if (sampling_ == GasSampling::cell) {
        const std::uint32_t c = voidage_.cell(i, k);
        uf += cell_velocity[c];
        eps += f.voidage[c];
      } else {
        uf += gas_.velocity_at(voidage_.position(i, k));
        eps += gas_.voidage_at(voidage_.position(i, k));
      }
    }
    uf /= kSatellites;
    eps /= kSatellites;
    rod_[i] = model_.evaluate(uf - ps.velocity[i], ps.axis[i], eps,
                              shapes_[static_cast<std::size_t>(ps.shape[i])]);
  }
  // Reaction to the cells with the satellites' weights (serial: fixed summation order).
  cell_drag_.assign(f.grid.cells(), Vec3::Zero());
  cell_lift_.assign(f.grid.cells(), Vec3::Zero());
  cell_beta_.assign(f.grid.cells(), 0.0);
  constexpr double w = 1.0 / kSatellites;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < kSatellites; ++k) {
      const std::uint32_t c = voidage_.cell(i, k);
      cell_drag_[c] += w * rod_[i].drag;
      cell_lift_[c] += w * rod_[i].lift;
      cell_beta_[c] += w * rod_[i].drag_per_slip;
    }
    report_.drag += rod_[i].drag;
    report_.lift += rod_[i].lift;
  }
}

void Coupler::apply_after_gas_step(const std::vector<Vec3>& u_before) {
  ParticleStore& ps = dem_.particles();
  GasFields& f = gas_.fields();
  const Grid& g = f.grid;
  const double vc = g.cell_volume();
  // The gas received -K V (u_new - u_s) + V explicit = -(F_d + F_L) - K V (u_new - u_old) per
  // cell. Giving the rods the extra K V (u_new - u_old), shared in proportion to their implicit
  // drag coefficients, is the drag linearised about the new gas velocity, and it makes the
  // exchange conserve momentum exactly.
  std::vector<Vec3>& extra = extra_;
  extra.assign(g.cells(), Vec3::Zero());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t c = g.index(i, j, k);
        const Vec3 u_new = f.cell_velocity(i, j, k);
        const double kk = f.exchange_coefficient[c];
        const Vec3 on_gas = vc * (-kk * (u_new - f.solids_velocity[c]) + f.explicit_source[c]);
        report_.force_on_gas += on_gas;
        if (k == 0) report_.bottom_row_force_on_gas_per_voidage += on_gas / f.voidage[c];
        if (cell_beta_[c] > 0) extra[c] = kk * vc * (u_new - u_before[c]) / cell_beta_[c];
      }
  const std::size_t n = ps.n_owned;
  constexpr double w = 1.0 / kSatellites;
  const Vec3 buoyancy = -gas_density_ * gravity_;  // per unit volume, if not in grad p
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 correction = Vec3::Zero();
    for (int s = 0; s < kSatellites; ++s)
      correction += w * rod_[i].drag_per_slip * extra[voidage_.cell(i, s)];
    const Vec3 exchange = rod_[i].drag + correction + rod_[i].lift;
    report_.force_on_particles += exchange;
    Vec3 pressure = Vec3::Zero();
    if (pressure_force_) {
      const double vp = ps.shapes[static_cast<std::size_t>(ps.shape[i])].volume;
      // -V_p grad p (Model A); without gravity in the gas equation the hydrostatic part of
      // grad p is missing, so buoyancy is added explicitly (model-equations.md section 2).
      pressure = -vp * gas_.pressure_gradient_at(ps.position[i]);
      if (!gas_gravity_) pressure += vp * buoyancy;
    }
    report_.pressure_gradient_force += pressure;
    ps.fluid_force[i] = exchange + pressure;
    ps.fluid_torque[i] = rod_[i].torque;
  }
}

}  // namespace rodbed
