#include "rodbed/analysis/timeseries_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "rodbed/case/derived.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

TimeseriesSummary summarise_timeseries(const CsvTable& series, const Case& c) {
  const std::vector<double>& t = series.column("time_s");
  const std::vector<double>& dp = series.column("pressure_drop_pa");
  const std::vector<double>& h = series.column("bed_height_m");
  TimeseriesSummary s;
  s.velocity = c.gas.inlet_velocity;
  // Weight less buoyancy: what the gas carries once its own hydrostatic head is removed.
  s.bed_weight = compute_case_info(c).pressure_drop_buoyant;
  s.window_start = c.time.average_start;
  s.window_end = c.time.end;
  if (window_stats(t, dp, s.window_start, s.window_end).samples < 2 && !t.empty()) {
    const double t_first = *std::min_element(t.begin(), t.end());
    const double t_last = *std::max_element(t.begin(), t.end());
    s.window_fallback = true;
    s.window_start = 0.5 * (t_first + t_last);
    s.window_end = t_last;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the series ends at %.4g s, before the measuring window %.4g-%.4g s; used "
                  "%.4g-%.4g s instead",
                  t_last, c.time.average_start, c.time.end, s.window_start, s.window_end);
    s.note = buf;
  }
  s.pressure_drop = window_stats(t, dp, s.window_start, s.window_end);
  s.bed_height = window_stats(t, h, s.window_start, s.window_end);
  if (s.pressure_drop.samples == 0) {
    throw InputError(series.source, "pressure_drop_pa", "no samples to average");
  }
  s.regime = classify_regime({s.pressure_drop.mean, s.pressure_drop.std_dev, s.bed_height.std_dev},
                             s.bed_weight, smallest_rod_diameter(c));
  return s;
}

namespace {
// %.9g, or an empty field for NaN (as CsvWriter writes it).
std::string number_field(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

std::vector<std::string> standard_error_notes(const TimeseriesSummary& s) {
  std::vector<std::string> notes;
  for (const auto& [name, stats] :
       {std::pair{"pressure drop", &s.pressure_drop}, std::pair{"bed height", &s.bed_height}}) {
    if (!stats->mean_error.reliable) {
      notes.push_back(std::string(name) +
                      ": standard error unreliable: " + stats->mean_error.reason);
    }
  }
  return notes;
}

void write_summary_csv(const std::string& path, const TimeseriesSummary& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw RunError("cannot write " + path);
  // The standard-error columns come after the older ones, so readers by position still work.
  std::fprintf(f,
               "velocity_m_s,pressure_drop_mean_pa,pressure_drop_std_pa,bed_height_mean_m,"
               "bed_height_std_m,regime,window_start_s,window_end_s,samples,bed_weight_pa,"
               "pressure_drop_se_pa,pressure_drop_autocorrelation_time_s,"
               "pressure_drop_se_reliable,bed_height_se_m,bed_height_autocorrelation_time_s,"
               "bed_height_se_reliable\n");
  std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g,%.9g,%zu,%.9g,%s,%s,%d,%s,%s,%d\n", s.velocity,
               s.pressure_drop.mean, s.pressure_drop.std_dev, s.bed_height.mean,
               s.bed_height.std_dev, regime_name(s.regime).c_str(), s.window_start, s.window_end,
               s.pressure_drop.samples, s.bed_weight,
               number_field(s.pressure_drop.mean_error.standard_error).c_str(),
               number_field(s.pressure_drop.autocorrelation_time_s()).c_str(),
               s.pressure_drop.mean_error.reliable ? 1 : 0,
               number_field(s.bed_height.mean_error.standard_error).c_str(),
               number_field(s.bed_height.autocorrelation_time_s()).c_str(),
               s.bed_height.mean_error.reliable ? 1 : 0);
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw RunError("writing " + path + " failed");
}

}  // namespace rodbed::analysis
