// Volume-averaged incompressible gas flow, Model A (Mahajan 2018, Eq. 18-19), advanced with
// PISO on the uniform staggered grid of GasFields:
//   d(eps)/dt + div(eps u) = 0
//   rho eps (du/dt + u.grad u) = -eps grad p + div(eps tau) + eps rho g - K (u - u_s) + f_expl
// (the momentum equation in its non-conservative form, i.e. Eq. 19 minus u times Eq. 18).
// Boundaries: inlet at z = 0 with the superficial velocity U0 imposed as a face flux; walls at
// x = 0, Lx, y = 0, Ly (no slip or free slip); outlet at z = Lz with fixed pressure.
// The discretisation is described in src/rodbed/cfd/README.md.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/cfd/gas_halo.hpp"
#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/pressure_solver.hpp"
#include "rodbed/parallel/communicator.hpp"

namespace rodbed {

namespace detail {
struct MomentumSystem;
}

struct GasStepReport {
  int pressure_iterations = 0;   // most hypre iterations among the step's pressure solves
  double pressure_residual = 0;  // largest final relative residual among them
  std::vector<PressureSolveResult> pressure_solves;  // every corrector, in order
  double continuity_error = 0;  // max |net mass imbalance| of a cell / max cell throughput
  double max_cfl = 0;           // max over cells of dt (|u|/dx + |v|/dy + |w|/dz)
  bool cfl_exceeded = false;    // max_cfl above GasSettings::max_cfl (reported, not enforced)
  int momentum_sweeps = 0;  // red-black Gauss-Seidel sweeps of the predictor (largest component)
  double momentum_residual = 0;  // its final relative residual
  // The exchange force -K (u - u_s) + f_expl (at the new velocity) that the gas's momentum
  // equations took over the box (N), and the part the side walls hold: the half cells between
  // a wall and the first cell centres, whose normal velocity the wall fixes. Together they are
  // the sum over the cells of V (-K (u_x - u_s) + f_expl) with the exchange velocity u_x of
  // GasFields::exchange_velocity; the inlet holds nothing (docs/model.md section 12).
  Vec3 exchange_force = Vec3::Zero();
  Vec3 exchange_force_on_walls = Vec3::Zero();
  // Wall time of the step's phases (s): checks, fluxes, assembly and predictor; each corrector
  // (system, hypre set-up and solve, velocity update), in order; final fluxes and this report.
  double momentum_seconds = 0;
  std::vector<double> corrector_seconds;
  double checks_seconds = 0;
};

// The gas over the whole grid in this process, or over the block of cells this process owns in
// a grid cut over processes (a decomposition of gas.cells into comm's ranks): then every field
// is held on the owned cells and `ghost_layers` (at least 1) layers of the neighbours' cells
// around them (cfd/grid.hpp), each process solves its own faces and cells, the ghosts are
// refreshed from their owners where a stencil needs them (gas_halo.hpp), and the pressure
// equation is one hypre system over all processes (the multigrid solver; the direct one needs
// the whole grid). Every gas step is collective. The results equal one process's up to the
// pressure solver's tolerance (the sweeps of the predictor give the same values, its norms and
// the sums of the report are added in another order).
class GasSolver {
 public:
  explicit GasSolver(const GasSettings& s);
  GasSolver(const GasSettings& s, const Decomposition& decomposition, const Communicator& comm,
            int ghost_layers);
  ~GasSolver();
  GasSolver(const GasSolver&) = delete;
  GasSolver& operator=(const GasSolver&) = delete;

  GasFields& fields() { return fields_; }
  [[nodiscard]] const GasFields& fields() const { return fields_; }
  [[nodiscard]] const Decomposition& decomposition() const { return decomposition_; }
  [[nodiscard]] const GasSettings& settings() const { return settings_; }
  [[nodiscard]] const Communicator& communicator() const { return comm_; }
  // Whether the grid is cut over processes (this process holds part of it).
  [[nodiscard]] bool cut() const { return halo_ != nullptr; }
  // The exchanges of a cut grid (null when it is whole here).
  [[nodiscard]] const GasHalo* halo() const { return halo_.get(); }

  // The fields of the whole grid on every process, from the owners' values (collective; the
  // fields themselves when the grid is whole here).
  [[nodiscard]] GasFields gathered_fields() const;
  // Takes every stored value (ghosts included) from fields of the whole grid, the same on every
  // process (a continued run's saved gas).
  void set_from_whole(const GasFields& whole);
  // Cuts the grid along new blocks (the rods' re-cut), the state kept exactly (collective).
  void recut(const Decomposition& decomposition);

  // Starts the gas over the present void fraction: uniform vertical velocity U0/eps on every
  // z face, the hydrostatic pressure, and voidage_old = voidage (no d eps/dt at the first step).
  void initialise_hydrostatic();
  // One gas step of length dt with the current voidage, voidage_old and exchange terms. It ends
  // with voidage_old = voidage: the caller sets the next void fraction in voidage, and the next
  // step's d eps/dt runs from this one's.
  void step(double dt);
  [[nodiscard]] const GasStepReport& last_report() const { return report_; }

  // Inlet minus outlet pressure, the paper's measurement: the mean pressure of the bottom row
  // (whose unknown is the inlet-plane pressure) minus the outlet pressure, minus the gas
  // hydrostatic head over the whole height when gravity acts on the gas (Pa).
  [[nodiscard]] double pressure_drop() const;
  // Height at which the pressure unknown of cell row k sits: the cell centre, except the bottom
  // row's, which is the inlet plane z = 0 (grids of more than one row).
  [[nodiscard]] double pressure_height(int k) const;

  // Interstitial gas velocity, trilinear from the staggered components (walls included).
  [[nodiscard]] Vec3 velocity_at(const Vec3& x) const;
  // Trilinear from the cell-centred pressure gradient (Pa/m).
  [[nodiscard]] Vec3 pressure_gradient_at(const Vec3& x) const;
  // Trilinear from the cell-centred void fraction.
  [[nodiscard]] double voidage_at(const Vec3& x) const;

  // Void fraction on a face of component d (arithmetic mean of the two cells; the adjacent
  // cell on a boundary face). The same value enters the fluxes and the momentum equation.
  [[nodiscard]] double face_voidage(int d, int i, int j, int k) const;
  // Volume flux eps u A through face (i, j, k) of component d (m^3/s), positive along +d.
  [[nodiscard]] double face_volume_flux(int d, int i, int j, int k) const;
  // Cell-centred pressure gradient (Pa/m) of cell (i, j, k).
  [[nodiscard]] Vec3 cell_pressure_gradient(int i, int j, int k) const;

 private:
  void assemble_momentum(double dt);
  void solve_predictor();
  void correct_pressure(double dt, bool new_matrix);
  void update_report(double dt);
  void account_exchange();
  [[nodiscard]] double face_pressure_difference(int d, int i, int j, int k) const;
  void update_fluxes();
  void build(const Decomposition& decomposition);
  void check_cells() const;
  [[nodiscard]] PressureSolveResult solve_pressure(const std::vector<double>& rhs);
  // Global indices of a stored lattice point.
  [[nodiscard]] std::array<int, 3> global(const std::array<int, 3>& local) const;
  void refresh_faces(std::array<std::vector<double>*, 3> faces) const;
  void refresh_velocity();

  GasSettings settings_;
  Decomposition decomposition_;  // the cells this process owns (parallel/decomposition.hpp)
  Communicator comm_;
  int ghost_layers_ = 1;                // where the grid is cut
  std::unique_ptr<GasHalo> halo_;       // where the grid is cut
  std::array<int, 3> origin_{0, 0, 0};  // global indices of the first stored cell
  GasFields fields_;
  Vec3 h_;
  std::unique_ptr<PressureSolver> pressure_solver_;
  std::unique_ptr<detail::MomentumSystem> momentum_;
  GasStepReport report_;
  PressureSolver::System pressure_system_;  // kept to avoid reallocating every correction
  std::array<std::vector<double>, 3> hat_, r_;
  std::vector<double> row_sums_;        // per lattice row, added in row order (predictor, exchange)
  std::vector<double> owned_pressure_;  // the owned cells' pressure, for the solver (cut grid)
};

}  // namespace rodbed
