// The CFD-DEM loop (Mahajan et al. 2018, section 2 and 5; docs/model.md sections 5 and 12,
// Model A). One step():
//   1. void fraction and mean rod velocity per cell from the 16 satellites of every rod;
//   2. per rod: gas velocity and voidage averaged over its satellites (the values of the cells
//      they lie in), slip, incidence angle, Re_s, drag (+ lift, pitching torque);
//      per cell: K_sl = |sum F_d| / (V_cell |u_f - u_s|) (capped), the rest explicit;
//   3. one gas step;
//   4. the drag is brought to the new gas velocity of each cell through K_sl, so that the
//      particles receive exactly the momentum the gas lost; -V_p grad p is added (new pressure);
//   5. gas_step / dem_step DEM sub-steps with these fluid forces and torques held fixed.
// Model A: the gas feels the reaction of drag and lift only, not of -V_p grad p. The fluid
// torques (pitching, rotational resistance) are not returned to the gas as a couple.
#pragma once

#include <vector>

#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/coupling/coupler_settings.hpp"
#include "rodbed/coupling/drag_shape.hpp"
#include "rodbed/coupling/rod_fluid_force.hpp"
#include "rodbed/coupling/rotational_torque.hpp"
#include "rodbed/coupling/thread_cell_sums.hpp"
#include "rodbed/coupling/void_fraction.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed {

struct CouplingReport {
  double time = 0;                         // s, after the step
  Vec3 force_on_particles = Vec3::Zero();  // drag + lift given to the rods (N)
  // exchange handed to the gas, sum over cells (N): what the gas's momentum equations took plus
  // what the side walls hold (GasStepReport::exchange_force, exchange_force_on_walls)
  Vec3 force_on_gas = Vec3::Zero();
  Vec3 drag = Vec3::Zero();                     // drag as evaluated before the gas step (N)
  Vec3 lift = Vec3::Zero();                     // N
  Vec3 pressure_gradient_force = Vec3::Zero();  // sum of -V_p grad p (N)
  Vec3 rotational_torque = Vec3::Zero();        // sum of the rotational resistance (N m)
  double solids_volume_grid = 0;                // sum of the cells' solids volume (m^3)
  double solids_volume_rods = 0;                // sum of the rods' volumes (m^3)
  double min_voidage = 1;
  std::size_t capped_cells = 0;  // cells where K_sl hit coupling.max_exchange_coefficient
  GasStepReport gas;
  // Wall time of the step's phases (s); the gas step's own phases are in `gas`.
  double deposition_seconds = 0;     // satellites, void fraction, mean rod velocity per cell
  double forces_seconds = 0;         // gas at the rods, drag and lift, exchange coefficients
  double interpolation_seconds = 0;  // drag to the new gas velocity, -V_p grad p, onto the rods
  double dem_seconds = 0;            // the DEM sub-steps (step() only)
};

// How a coupled run begins. fresh: the rods are deposited, voidage_old = voidage (no d eps/dt
// at the first step) and the gas starts hydrostatic over that void fraction. continued: the gas
// fields are those of the saved run (voidage_old included) and are left exactly as they are.
enum class CouplerStart { fresh, continued };

class Coupler {
 public:
  // Make it after the rods are placed (and, for a continued run, the gas fields restored).
  Coupler(const CouplerSettings& s, DemSystem& dem, GasSolver& gas, CouplerStart start);

  // One gas step, then gas_step / dem_step DEM sub-steps with the fluid forces held fixed.
  void step();
  [[nodiscard]] double time() const { return dem_.time(); }
  [[nodiscard]] const CouplingReport& last_report() const { return report_; }
  [[nodiscard]] int dem_substeps() const { return substeps_; }
  [[nodiscard]] const VoidFraction& void_fraction() const { return voidage_; }
  [[nodiscard]] const RodFluidModel& model() const { return model_; }

  // Steps 1-4 only (no DEM sub-steps): evaluates and stores the fluid forces of the rods for
  // the present state; step() = exchange() + sub-steps. Exposed for frozen-bed tests.
  void exchange();

  // The gas velocity rod i sees with the current gas fields and its satellites of the last
  // deposit, sampled as the rod forces are: the mean over the satellites of the velocities of
  // the cells that contain them (the weights of the void fraction and of the exchange, and the
  // cell-centre velocity K_sl acts on; a trilinear interpolant would fall to zero at a no-slip
  // wall and starve the rods in the outer half of every wall cell of drag).
  [[nodiscard]] Vec3 sampled_gas_velocity(std::size_t i) const;

 private:
  void compute_rod_forces(const std::vector<Vec3>& cell_velocity);
  void apply_after_gas_step(const std::vector<Vec3>& cell_velocity_before);
  void reset_report();
  void follow_recut();

  DemSystem& dem_;
  GasSolver& gas_;
  RodFluidModel model_;
  VoidFraction voidage_;
  std::vector<DragShape> shapes_;
  std::vector<RotationalResistance> resistance_;  // per species
  bool coupled_ = true;
  bool gas_on_ = true;
  bool pressure_force_ = true;
  bool gas_gravity_ = true;
  double max_k_ = 1e6;
  double gas_dt_ = 1e-4, dem_dt_ = 5e-6;
  int substeps_ = 20;
  std::size_t recuts_seen_ = 0;
  Vec3 gravity_;
  double gas_density_ = 1.2;

  // Per rod (owned), from compute_rod_forces().
  std::vector<RodFluidForce> rod_;
  // Per cell.
  std::vector<Vec3> cell_drag_, cell_lift_;
  std::vector<double> cell_beta_;   // sum of the satellites' shares of drag_per_slip (kg/s)
  std::vector<Vec3> u_before_;      // cell-centre gas velocity before the gas step
  std::vector<Vec3> extra_;         // K V (u_new - u_old) / beta per cell (apply_after_gas_step)
  std::vector<Vec3> grad_p_;        // cell-centred pressure gradient after the gas step
  std::vector<Vec3> gas_rotation_;  // (1/2) curl u per cell (coupling.rotational_torque on)
  // Per-thread partial sums, kept between steps (no allocation in the step).
  struct CellForces {
    std::vector<Vec3> drag, lift;
    std::vector<double> beta;
    Vec3 drag_total = Vec3::Zero(), lift_total = Vec3::Zero(), rotational_total = Vec3::Zero();
    CellSpan span;  // the cells added into since the last clear (thread_cell_sums.hpp)
  };
  std::vector<CellForces> force_partial_;
  struct ReportSums {
    Vec3 force_on_gas = Vec3::Zero();
    Vec3 force_on_particles = Vec3::Zero(), pressure_gradient_force = Vec3::Zero();
  };
  std::vector<ReportSums> apply_partial_;
  CouplingReport report_;
};

}  // namespace rodbed
