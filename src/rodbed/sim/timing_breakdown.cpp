#include "rodbed/sim/timing_breakdown.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace rodbed {

void TimingBreakdown::add_gas_step(const GasStepReport& r) {
  add(Phase::momentum, r.momentum_seconds);
  add(Phase::gas_checks, r.checks_seconds);
  const std::size_t n = r.corrector_seconds.size();
  if (corrector_seconds_.size() < n) {
    corrector_seconds_.resize(n, 0.0);
    corrector_iterations_.resize(n, 0);
  }
  for (std::size_t k = 0; k < n; ++k) corrector_seconds_[k] += r.corrector_seconds[k];
  for (std::size_t k = 0; k < std::min(n, r.pressure_solves.size()); ++k)
    corrector_iterations_[k] += r.pressure_solves[k].iterations;
  ++gas_steps_;
}

void TimingBreakdown::add_step(const CouplingReport& r) {
  add(Phase::deposition, r.deposition_seconds);
  add(Phase::forces, r.forces_seconds);
  add(Phase::interpolation, r.interpolation_seconds);
  add(Phase::dem, r.dem_seconds);
  add_gas_step(r.gas);
}

std::vector<TimingBreakdown::Row> TimingBreakdown::rows(double loop_seconds) const {
  const auto s = [&](Phase p) { return seconds_[static_cast<std::size_t>(p)]; };
  std::vector<Row> out = {{"dem_substeps", "DEM sub-steps", s(Phase::dem), false},
                          {"deposition", "deposition + void fraction", s(Phase::deposition), true},
                          {"drag_exchange", "drag + exchange coefficients", s(Phase::forces), true},
                          {"momentum_predictor", "momentum predictor", s(Phase::momentum), true}};
  const auto iterations = hypre_iterations_per_step();
  for (std::size_t k = 0; k < corrector_seconds_.size(); ++k)
    out.push_back({fmt::format("pressure_correction_{}", k + 1),
                   fmt::format("pressure correction {} ({:.1f} it)", k + 1, iterations[k]),
                   corrector_seconds_[k], true});
  out.push_back({"gas_checks", "gas fluxes + checks", s(Phase::gas_checks), true});
  out.push_back({"interpolation", "interpolation to rods", s(Phase::interpolation), true});
  out.push_back({"output", "output", s(Phase::output), false});
  out.push_back({"guards", "guards", s(Phase::guards), false});
  double sum = 0;
  for (const Row& r : out) sum += r.seconds;
  out.push_back({"other", "other", loop_seconds - sum, false});
  return out;
}

std::vector<double> TimingBreakdown::hypre_iterations_per_step() const {
  std::vector<double> it;
  for (const long long n : corrector_iterations_)
    it.push_back(gas_steps_ > 0 ? static_cast<double>(n) / static_cast<double>(gas_steps_) : 0.0);
  return it;
}

double TimingBreakdown::gas_coupling_seconds() const {
  double sum = 0;
  for (const Row& r : rows(0.0))
    if (r.gas_or_coupling) sum += r.seconds;
  return sum;
}

std::string TimingBreakdown::table(double loop_seconds, int threads) const {
  const double steps = static_cast<double>(std::max(1LL, gas_steps_));
  const auto pct = [&](double v) { return loop_seconds > 0 ? 100.0 * v / loop_seconds : 0.0; };
  std::string t = fmt::format("Timing breakdown: {:.3f} s loop, {} gas steps, {} threads\n",
                              loop_seconds, gas_steps_, threads);
  t += fmt::format("  {:<34} {:>10} {:>8} {:>14}\n", "phase", "seconds", "% loop", "ms/gas step");
  for (const Row& r : rows(loop_seconds))
    t += fmt::format("  {:<34} {:>10.3f} {:>8.1f} {:>14.3f}\n", r.label, r.seconds, pct(r.seconds),
                     1e3 * r.seconds / steps);
  const double gc = gas_coupling_seconds();
  t += fmt::format("  {:<34} {:>10.3f} {:>8.1f} {:>14.3f}\n", "gas + coupling (sum)", gc, pct(gc),
                   1e3 * gc / steps);
  return t;
}

nlohmann::json TimingBreakdown::json(double loop_seconds) const {
  const double steps = static_cast<double>(std::max(1LL, gas_steps_));
  const auto pct = [&](double v) { return loop_seconds > 0 ? 100.0 * v / loop_seconds : 0.0; };
  nlohmann::json phases = nlohmann::json::array();
  for (const Row& r : rows(loop_seconds))
    phases.push_back({{"phase", r.key},
                      {"label", r.label},
                      {"seconds", r.seconds},
                      {"percent_of_loop", pct(r.seconds)},
                      {"ms_per_gas_step", 1e3 * r.seconds / steps}});
  const double gc = gas_coupling_seconds();
  return {{"phases", phases},
          {"hypre_iterations_per_gas_step", hypre_iterations_per_step()},
          {"gas_coupling_s", gc},
          {"gas_coupling_percent_of_loop", pct(gc)}};
}

}  // namespace rodbed
