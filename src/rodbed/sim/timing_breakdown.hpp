// Where the coupled step's wall time goes, phase by phase, in the manner of LAMMPS's timing
// breakdown: DEM sub-steps, deposition and void fraction, drag and exchange coefficients, the
// gas momentum predictor, each pressure correction (with its hypre iterations), the gas step's
// closing fluxes and checks, interpolation of the exchange back to the rods, output and guards.
// Printed at the end of `rodbed run` and `rodbed bench --coupled`, and written to summary.json's
// `performance` block, so that grids and steps can be chosen by their cost.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/coupling/coupler.hpp"

namespace rodbed {

class TimingBreakdown {
 public:
  enum class Phase { dem, deposition, forces, momentum, gas_checks, interpolation, output, guards };

  struct Row {
    std::string key;    // stable name in summary.json, e.g. "pressure_correction_1"
    std::string label;  // for the table
    double seconds = 0;
    bool gas_or_coupling = false;  // counts towards the gas + coupling share
  };

  void add(Phase p, double seconds) { seconds_[static_cast<std::size_t>(p)] += seconds; }
  // The phases of one coupled step (coupler.step(): the gas step's included).
  void add_step(const CouplingReport& r);
  // The phases of a gas step on its own (gas without coupling).
  void add_gas_step(const GasStepReport& r);

  [[nodiscard]] long long gas_steps() const { return gas_steps_; }
  // Every phase, then "other": loop_seconds minus their sum (loop bookkeeping, progress).
  [[nodiscard]] std::vector<Row> rows(double loop_seconds) const;
  // Mean hypre iterations per gas step of each corrector.
  [[nodiscard]] std::vector<double> hypre_iterations_per_step() const;
  [[nodiscard]] double gas_coupling_seconds() const;
  // The table printed at the end of a run.
  [[nodiscard]] std::string table(double loop_seconds, int threads) const;
  // phases (key, label, seconds, percent_of_loop, ms_per_gas_step), hypre iterations per
  // corrector and the gas + coupling share: merged into summary.json's performance block.
  [[nodiscard]] nlohmann::json json(double loop_seconds) const;

 private:
  static constexpr std::size_t kPhases = 8;
  std::array<double, kPhases> seconds_{};
  std::vector<double> corrector_seconds_;
  std::vector<long long> corrector_iterations_;
  long long gas_steps_ = 0;
};

}  // namespace rodbed
