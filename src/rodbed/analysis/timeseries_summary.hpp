// A run's time series reduced to what a sweep plots: mean and fluctuation of the pressure drop
// and the bed height over the measuring window, and the regime (Figs 13-16 of Mahajan et al.
// 2018).
#pragma once

#include <string>
#include <vector>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/analysis/window_stats.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::analysis {

struct TimeseriesSummary {
  double velocity = 0;  // superficial inlet velocity U_0 (m/s)
  double window_start = 0, window_end = 0;
  bool window_fallback = false;  // the case's window held too few samples; see note
  std::string note;
  WindowStats pressure_drop, bed_height;
  double bed_weight = 0;  // buoyant bed weight per cross-section (Pa)
  Regime regime = Regime::packed;
};

// Window [time.average_start, time.end] of the case; when fewer than two samples fall inside
// (a run stopped early), the later half of the recorded series is used and the note says so.
// Needs columns time_s, pressure_drop_pa, bed_height_m.
TimeseriesSummary summarise_timeseries(const CsvTable& series, const Case& c);

// One note per mean whose standard error is unreliable (the window too short for it).
std::vector<std::string> standard_error_notes(const TimeseriesSummary& s);

// summary.csv: one header line and one row (the columns of a sweep's table, the window, and
// each mean's standard error, autocorrelation time and reliability as 1 or 0).
void write_summary_csv(const std::string& path, const TimeseriesSummary& s);

}  // namespace rodbed::analysis
