#include "rodbed/coupling/coupler.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "rodbed/cfd/cell_interpolation.hpp"
#include "rodbed/cfd/gas_rotation.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/parallel_chunks.hpp"
#include "rodbed/core/stopwatch.hpp"

namespace rodbed {
namespace {

bool owned_cell(const Grid& g, std::size_t c) {
  const auto ijk = g.stored_cell(c);
  return g.owned.contains(ijk[0], ijk[1], ijk[2]);
}

// Owners' values into a cut grid's ghost cells.
void refresh_cells(const GasSolver& gas, std::vector<Vec3>& field) {
  if (!gas.cut()) return;
  gas.halo()->refresh(
      HaloField{GasLattice::cells, std::span<double>(field.data()->data(), 3 * field.size()), 3});
}

}  // namespace

Coupler::Coupler(const CouplerSettings& s, DemSystem& dem, GasSolver& gas, CouplerStart start)
    : dem_(dem),
      gas_(gas),
      model_(s.model),
      voidage_(dem.particles().shapes, Halo(gas.decomposition(), dem.communicator()),
               gas.cut() ? gas.halo() : nullptr),
      coupled_(s.exchange),
      gas_on_(s.gas),
      pressure_force_(s.pressure_gradient_force),
      gas_gravity_(s.gas_gravity),
      max_k_(s.max_exchange_coefficient),
      gas_dt_(s.gas_step),
      dem_dt_(s.dem_step),
      substeps_(s.dem_steps_per_gas_step),
      gravity_(s.gravity),
      gas_density_(s.gas_density) {
  for (const RodShape& rod : dem.particles().shapes) {
    shapes_.push_back(DragShape::of_rod(rod.radius, rod.shaft_length));
    resistance_.push_back(
        RotationalResistance::of_rod(rod.radius, rod.shaft_length, s.gas_viscosity));
  }
  recuts_seen_ = dem.recuts();
  if (gas.cut() && !(gas.decomposition().cell_blocks() == dem.halo().decomposition().cell_blocks()))
    throw std::logic_error("Coupler: the gas grid is cut along other blocks than the rods'");
  if (start == CouplerStart::fresh) {
    voidage_.deposit(dem_.particles(), gas_.fields());
    gas_.initialise_hydrostatic();  // over the void fraction just deposited
  }
}

void Coupler::step() {
  exchange();
  Stopwatch clock;
  for (int s = 0; s < substeps_; ++s) dem_.step(dem_dt_);
  follow_recut();
  report_.dem_seconds = clock.lap();
  report_.time = dem_.time();
}

// A cut gas grid follows the rods' blocks: when the DEM has cut the bed afresh (at a neighbour
// list rebuild), the gas is cut along the new blocks with its state kept, before the next
// deposit needs the new blocks' cells.
void Coupler::follow_recut() {
  if (!gas_.cut() || dem_.recuts() == recuts_seen_) return;
  recuts_seen_ = dem_.recuts();
  gas_.recut(dem_.halo().decomposition());
  voidage_.set_cut(gas_.halo());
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
  const Communicator& comm = voidage_.halo().communicator();
  report_.solids_volume_rods = comm.sum(voidage_.rods_volume());
  report_.min_voidage = comm.min(voidage_.min_voidage());
  const Halo& halo = voidage_.halo();
  report_.deposition_seconds = clock.lap();

  const Grid& g = f.grid;
  std::vector<Vec3>& u_before = u_before_;
  u_before.resize(g.cells());
  const auto extent = g.stored_extent();
  const int rows = extent[1] * extent[2];
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r) {
    const int j = r % extent[1] + g.stored.lo[1], k = r / extent[1] + g.stored.lo[2];
    for (int i = g.stored.lo[0]; i < g.stored.hi[0]; ++i)
      u_before[g.index(i, j, k)] = f.exchange_velocity(i, j, k);
  }

  if (coupled_) {
    compute_rod_forces(u_before);
    const double vc = g.cell_volume();
    const auto cells = static_cast<long long>(g.cells());
    std::size_t capped = 0;  // an integer sum: the same in any order
#pragma omp parallel for schedule(static) reduction(+ : capped)
    for (long long cc = 0; cc < cells; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      const double slip = (u_before[c] - f.solids_velocity[c]).norm();
      const double fd = cell_drag_[c].norm();
      // CFDEM implicitCouple: K = |sum F_d| / (V |u_f - u_s|), capped (kg/m^3/s).
      double k = 0;
      if (fd > 0) k = fd >= max_k_ * vc * slip ? max_k_ : fd / (vc * slip);
      if (fd > 0 && k == max_k_ && (!gas_.cut() || owned_cell(g, c))) ++capped;
      f.exchange_coefficient[c] = k;
      // The gas feels -K (u_f - u_s) + explicit; at the present u_f this is -(F_d + F_L) / V.
      f.explicit_source[c] =
          -(cell_drag_[c] + cell_lift_[c]) / vc + k * (u_before[c] - f.solids_velocity[c]);
    }
    report_.capped_cells = halo.sum_over_cells(capped);
  } else {
    std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), 0.0);
    std::fill(f.explicit_source.begin(), f.explicit_source.end(), Vec3::Zero());
  }

  report_.forces_seconds = clock.lap();

  gas_.step(gas_dt_);
  report_.gas = gas_.last_report();
  clock.lap();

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
    const auto c = g.stored_cell(voidage_.cell(i, k));
    uf += f.exchange_velocity(c[0], c[1], c[2]);
  }
  return uf / kSatellites;
}

void Coupler::compute_rod_forces(const std::vector<Vec3>& cell_velocity) {
  const ParticleStore& ps = dem_.particles();
  const GasFields& f = gas_.fields();
  const std::size_t n = ps.n_owned;
  const std::size_t cells = f.grid.cells();
  rod_.resize(n);
  cell_drag_.resize(cells);
  cell_lift_.resize(cells);
  cell_beta_.resize(cells);
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (force_partial_.size() < threads) force_partial_.resize(threads);
  constexpr double w = 1.0 / kSatellites;
  const bool rotational = model_.rotational_torque != RotationalTorqueId::off;
  // Without a lift model every rod's lift is zero: its cell sums stay zero and are not formed.
  const bool lifting = model_.lift != LiftId::off;
  if (!lifting) std::fill(cell_lift_.begin(), cell_lift_.end(), Vec3::Zero());
  // (1/2) curl u per cell, sampled at the satellites' cells like the velocity (section 10.1)
  if (rotational) {
    gas_rotation_ = cell_gas_rotation(f);
    refresh_cells(gas_, gas_rotation_);
  }
#pragma omp parallel
  {
    // Each thread takes a contiguous range of rods and adds their reactions into its own cell
    // sums with the satellites' weights; the sums are added in thread order (deterministic; one
    // thread sums in rod order).
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    CellForces& mine = force_partial_[static_cast<std::size_t>(t)];
    clear_cell_sums(mine.drag, cells, mine.span, Vec3(Vec3::Zero()));
    if (lifting) clear_cell_sums(mine.lift, cells, mine.span, Vec3(Vec3::Zero()));
    clear_cell_sums(mine.beta, cells, mine.span, 0.0);
    // Totals and the span of touched cells in locals, stored once: the threads' partial structs
    // share cache lines, and a store per rod into them made the second thread slower than none
    // (false sharing).
    CellSpan span;
    Vec3 drag_total = Vec3::Zero(), lift_total = Vec3::Zero(), rotational_total = Vec3::Zero();
    const auto [first, last] = chunk_range(n, nt, t);
    // The rods four at a time (RodFluidModel::evaluate_four); the lanes past the chunk's end
    // repeat its last rod and are dropped. A rod's force does not depend on its lane.
    FourRodInputs four;
    std::array<RodFluidForce, 4> four_forces;
    for (std::size_t i0 = first; i0 < last; i0 += 4) {
      const std::size_t group = std::min<std::size_t>(4, last - i0);
      for (std::size_t q = 0; q < 4; ++q) {
        const std::size_t i = i0 + std::min(q, group - 1);
        // Gas velocity and voidage at the rod: mean over its satellites of the values of the
        // cells they lie in (the weights of the void fraction and of the exchange; see
        // sampled_gas_velocity).
        Vec3 uf = Vec3::Zero();
        double eps = 0;
        for (int k = 0; k < kSatellites; ++k) {
          const std::uint32_t c = voidage_.cell(i, k);
          uf += cell_velocity[c];
          eps += f.voidage[c];
        }
        uf /= kSatellites;
        eps /= kSatellites;
        four.slip[q] = uf - ps.velocity[i];
        four.axis[q] = ps.axis[i];
        four.eps[q] = eps;
        four.shape[q] = &shapes_[static_cast<std::size_t>(ps.shape[i])];
      }
      model_.evaluate_four(four, four_forces);
      for (std::size_t i = i0; i < i0 + group; ++i) {
        const auto sh = static_cast<std::size_t>(ps.shape[i]);
        RodFluidForce& r = rod_[i] = four_forces[i - i0];
        if (rotational) {
          Vec3 gas_omega = Vec3::Zero();
          for (int k = 0; k < kSatellites; ++k) gas_omega += gas_rotation_[voidage_.cell(i, k)];
          const RodShape& shape = ps.shapes[sh];
          r.rotational = rotational_torque_over_step(
              model_.rotational_torque, ps.omega[i] - gas_omega / kSatellites, ps.axis[i],
              resistance_[sh], shape.axial_inertia, shape.transverse_inertia, gas_dt_,
              model_.gas_density, model_.gas_viscosity);
        }
        // The reaction with the satellites' weights, once per run of satellites in one cell
        // (VoidFraction::for_each_run).
        voidage_.for_each_run(i, [&](std::uint32_t c, int satellites) {
          const double share = w * static_cast<double>(satellites);
          span.cover(c);
          mine.drag[c] += share * r.drag;
          if (lifting) mine.lift[c] += share * r.lift;
          mine.beta[c] += share * r.drag_per_slip;
        });
        drag_total += r.drag;
        lift_total += r.lift;
        rotational_total += r.rotational;
      }
    }
    mine.drag_total = drag_total;
    mine.lift_total = lift_total;
    mine.rotational_total = rotational_total;
    mine.span = span;
#pragma omp barrier
    const CellSumShare share = cell_sum_share(cells, covered_by(force_partial_, nt), nt, t);
    using Cells = std::vector<Vec3>;
    add_thread_sums(
        cell_drag_, share, force_partial_, nt,
        [](const CellForces& s) -> const Cells& { return s.drag; }, Vec3(Vec3::Zero()));
    if (lifting)
      add_thread_sums(
          cell_lift_, share, force_partial_, nt,
          [](const CellForces& s) -> const Cells& { return s.lift; }, Vec3(Vec3::Zero()));
    add_thread_sums(
        cell_beta_, share, force_partial_, nt,
        [](const CellForces& s) -> const std::vector<double>& { return s.beta; }, 0.0);
#pragma omp single
    for (std::size_t q = 0; q < static_cast<std::size_t>(nt); ++q) {
      report_.drag += force_partial_[q].drag_total;
      report_.lift += force_partial_[q].lift_total;
      report_.rotational_torque += force_partial_[q].rotational_total;
    }
  }
  // The rods of the other processes reacted on cells of this one too: the cells' sums over all
  // (deposited, never lumped, so the exchange does not depend on the cut).
  voidage_.sum_cells(cell_drag_);
  if (lifting) voidage_.sum_cells(cell_lift_);
  voidage_.sum_cells(cell_beta_);
  const Communicator& comm = voidage_.halo().communicator();
  report_.drag = comm.sum(report_.drag);
  report_.lift = comm.sum(report_.lift);
  report_.rotational_torque = comm.sum(report_.rotational_torque);
}

void Coupler::apply_after_gas_step(const std::vector<Vec3>& u_before) {
  ParticleStore& ps = dem_.particles();
  GasFields& f = gas_.fields();
  const Grid& g = f.grid;
  const double vc = g.cell_volume();
  const std::size_t cells = g.cells();
  const std::size_t n = ps.n_owned;
  constexpr double w = 1.0 / kSatellites;
  const Vec3 buoyancy = -gas_density_ * gravity_;  // per unit volume, if not in grad p
  std::vector<Vec3>& extra = extra_;
  extra.resize(cells);
  grad_p_.resize(cells);
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  apply_partial_.resize(threads);
  for (ReportSums& sums : apply_partial_) sums = ReportSums{};
  const bool cut = gas_.cut();
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    ReportSums& mine = apply_partial_[static_cast<std::size_t>(t)];
    // The gas received -K V (u_new - u_s) + V explicit = -(F_d + F_L) - K V (u_new - u_old)
    // per cell. Giving the rods the extra K V (u_new - u_old), shared in proportion to their
    // implicit drag coefficients, is the drag linearised about the new gas velocity, and it
    // makes the exchange conserve momentum exactly.
    // Sums in locals, stored once (see compute_rod_forces: no stores into shared lines per item).
    Vec3 force_on_gas = Vec3::Zero(), force_on_particles = Vec3::Zero(),
         pressure_gradient_force = Vec3::Zero();
    const auto [c0, c1] = chunk_range(cells, nt, t);
    for (std::size_t c = c0; c < c1; ++c) {
      const auto [i, j, k] = g.stored_cell(c);
      // a cut grid's ghost cells are their owners' to count, and the outer layer has no
      // neighbours for the pressure gradient (refreshed below)
      const bool mine_here = !cut || g.owned.contains(i, j, k);
      const Vec3 u_new = f.exchange_velocity(i, j, k);
      const double kk = f.exchange_coefficient[c];
      const Vec3 on_gas = vc * (-kk * (u_new - f.solids_velocity[c]) + f.explicit_source[c]);
      if (mine_here) force_on_gas += on_gas;
      extra[c] =
          cell_beta_[c] > 0 ? Vec3(kk * vc * (u_new - u_before[c]) / cell_beta_[c]) : Vec3::Zero();
      if (pressure_force_)
        grad_p_[c] = mine_here ? gas_.cell_pressure_gradient(i, j, k) : Vec3::Zero();
    }
#pragma omp barrier
#pragma omp master
    if (pressure_force_) refresh_cells(gas_, grad_p_);  // MPI from the main thread only
#pragma omp barrier
    const CellInterpolation grad_p_at(g);
    const auto [first, last] = chunk_range(n, nt, t);
    for (std::size_t i = first; i < last; ++i) {
      Vec3 correction = Vec3::Zero();
      for (int s = 0; s < kSatellites; ++s)
        correction += w * rod_[i].drag_per_slip * extra[voidage_.cell(i, s)];
      const Vec3 exchange = rod_[i].drag + correction + rod_[i].lift;
      force_on_particles += exchange;
      Vec3 pressure = Vec3::Zero();
      if (pressure_force_) {
        const double vp = ps.shapes[static_cast<std::size_t>(ps.shape[i])].volume;
        // -V_p grad p (Model A); without gravity in the gas equation the hydrostatic part of
        // grad p is missing, so buoyancy is added explicitly (docs/model.md section 11).
        pressure = -vp * grad_p_at.at(ps.position[i], [&](std::size_t c) { return grad_p_[c]; });
        if (!gas_gravity_) pressure += vp * buoyancy;
      }
      pressure_gradient_force += pressure;
      ps.fluid_force[i] = exchange + pressure;
      ps.fluid_torque[i] = rod_[i].torque + rod_[i].rotational;
    }
    mine.force_on_gas = force_on_gas;
    mine.force_on_particles = force_on_particles;
    mine.pressure_gradient_force = pressure_gradient_force;
  }
  // Partial sums in thread order: deterministic; one thread sums in the serial order.
  for (std::size_t q = 0; q < threads; ++q) {
    report_.force_on_gas += apply_partial_[q].force_on_gas;
    report_.force_on_particles += apply_partial_[q].force_on_particles;
    report_.pressure_gradient_force += apply_partial_[q].pressure_gradient_force;
  }
  // Rods are each process's own; the cells are every process's while the gas is whole on each.
  const Halo& halo = voidage_.halo();
  const Communicator& comm = halo.communicator();
  report_.force_on_particles = comm.sum(report_.force_on_particles);
  report_.pressure_gradient_force = comm.sum(report_.pressure_gradient_force);
  if (!halo.cells_whole_everywhere()) report_.force_on_gas = comm.sum(report_.force_on_gas);
}

}  // namespace rodbed
