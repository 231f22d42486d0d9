#include "rodbed/sim/run_summary.hpp"

#include "rodbed/analysis/window_stats.hpp"
#include "rodbed/case/derived.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/io/json_output.hpp"

namespace rodbed {

RunSummary::RunSummary(const Case& c, const std::string& out_dir, std::size_t rods)
    : out_dir_(out_dir),
      window_start_(c.time.average_start),
      window_end_(c.time.end),
      gas_(c.gas.enabled),
      bed_weight_(compute_case_info(c).pressure_drop_buoyant),
      rod_diameter_(smallest_rod_diameter(c)) {
  json_["case"] = c.name;
  json_["rodbed_version"] = kVersion;
  json_["rods"] = rods;
  json_["inlet_velocity_m_per_s"] = c.gas.inlet_velocity;
  json_["preset"] = c.coupling.preset;
  json_["drag"] = c.coupling.drag;
  json_["voidage"] = c.coupling.voidage;
  json_["lift"] = c.coupling.lift;
  json_["torque"] = c.coupling.torque;
}

void RunSummary::write_failure(const std::string& problem, double time) {
  json_["status"] = "failed";
  json_["failure"] = problem;
  json_["failure_time_s"] = time;
  if (writes_) write_summary(out_dir_, json_);
}

void RunSummary::write_failed(const std::string& problem, double time,
                              const std::string& last_good) {
  json_["last_good_checkpoint"] = last_good;
  write_failure(problem, time);
}

void RunSummary::write_cfl_exceeded(const std::string& problem, double time,
                                    const std::string& checkpoint) {
  json_["checkpoint"] = checkpoint;
  write_failure(problem, time);
}

const nlohmann::json& RunSummary::write_interrupted(double time, const std::string& checkpoint) {
  json_["status"] = "interrupted";
  json_["time_s"] = time;
  json_["checkpoint"] = checkpoint;
  if (writes_) write_summary(out_dir_, json_);
  return json_;
}

// Means and fluctuations over the measuring window, with the standard error of each mean from
// batch means (docs/model.md section 16); NaN -> null.
void RunSummary::add_window_statistics(const std::vector<std::vector<double>>& rows) {
  double t0 = window_start_, t1 = window_end_;
  if (t0 >= t1) t0 = 0.5 * t1;  // a short run: the second half
  std::vector<double> t, dp, h;
  for (const auto& row : rows) {
    t.push_back(row[0]);
    dp.push_back(row[1]);
    h.push_back(row[2]);
  }
  const auto dps = analysis::window_stats(t, dp, t0, t1);
  const auto hs = analysis::window_stats(t, h, t0, t1);
  auto put_error = [this](const std::string& name, const std::string& unit,
                          const analysis::WindowStats& s) {
    json_[name + "_se_" + unit] = s.mean_error.standard_error;
    json_[name + "_autocorrelation_time_s"] = s.autocorrelation_time_s();
    json_[name + "_se_reliable"] = s.mean_error.reliable;
    if (!s.mean_error.reliable) json_[name + "_se_note"] = s.mean_error.reason;
  };
  json_["averaging_window_s"] = {t0, t1};
  json_["samples"] = dps.samples;
  if (gas_) {
    json_["pressure_drop_mean_pa"] = dps.mean;
    json_["pressure_drop_std_pa"] = dps.std_dev;
    put_error("pressure_drop", "pa", dps);
    json_["regime"] = analysis::regime_name(
        analysis::classify_regime({dps.mean, dps.std_dev, hs.std_dev}, bed_weight_, rod_diameter_));
  }
  json_["bed_weight_pa"] = bed_weight_;
  json_["bed_height_mean_m"] = hs.mean;
  json_["bed_height_std_m"] = hs.std_dev;
  put_error("bed_height", "m", hs);
}

const nlohmann::json& RunSummary::write_completed(double time,
                                                  const std::vector<std::vector<double>>& rows,
                                                  const RunPerformance& p,
                                                  const TimingBreakdown& timing) {
  add_window_statistics(rows);
  const double loop = p.loop_wall_s;
  const double steps = static_cast<double>(p.dem_steps);
  const double n = static_cast<double>(p.rods);
  json_["performance"] = {{"wall_s", p.wall_s},
                          {"loop_wall_s", loop},
                          {"dem_steps", p.dem_steps},
                          {"gas_steps", p.gas_steps},
                          {"threads", p.threads},
                          {"processes", p.processes},
                          {"steps_per_s", loop > 0 ? steps / loop : 0.0},
                          {"particle_steps_per_s", loop > 0 ? n * steps / loop : 0.0}};
  json_["performance"].update(timing.json(loop));
  json_["time_s"] = time;
  json_["status"] = "completed";
  if (writes_) write_summary(out_dir_, json_);
  return json_;
}

}  // namespace rodbed
