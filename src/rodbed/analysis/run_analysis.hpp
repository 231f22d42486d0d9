// The whole analysis of one run folder, without the file formats of the snapshots: the caller
// (rodbed analyse) supplies how frames are loaded, so this is testable on constructed frames.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rodbed/analysis/frame_analysis.hpp"
#include "rodbed/analysis/timeseries_summary.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::analysis {

struct RunSources {
  const CsvTable* timeseries = nullptr;  // RUN_DIR/timeseries.csv, if there is one
  std::vector<double> rod_frame_times;   // in time order
  std::function<RodFrame(std::size_t)> load_rod_frame;
  // Cell voidage on the case's gas grid from the gas snapshot nearest to a time, if any.
  std::function<std::optional<std::vector<double>>(double)> gas_voidage;
};

struct RunAnalysisReport {
  std::optional<TimeseriesSummary> summary;
  std::size_t frames_used = 0;
  double frames_from = 0, frames_to = 0;  // time span of the frames analysed (s)
  std::vector<std::string> notes;         // fallbacks and omissions, for the user
};

// Writes summary.csv (from the time series) and the frame tables of FrameAnalysis and
// snapshot_tables.hpp into OUT_DIR (created if needed). Frames inside the measuring window
// [time.average_start, time.end] are used; when none is inside, all frames are, with a note.
// The snapshot picture shows the last frame used.
RunAnalysisReport analyse_run(const Case& c, const RunSources& sources, const std::string& out_dir,
                              const FrameAnalysisSettings& settings = {});

}  // namespace rodbed::analysis
