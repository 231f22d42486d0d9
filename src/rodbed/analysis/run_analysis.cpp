#include "rodbed/analysis/run_analysis.hpp"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "rodbed/analysis/rod_voidage.hpp"
#include "rodbed/analysis/snapshot_tables.hpp"
#include "rodbed/cfd/grid.hpp"

namespace rodbed::analysis {

RunAnalysisReport analyse_run(const Case& c, const RunSources& sources, const std::string& out_dir,
                              const FrameAnalysisSettings& settings) {
  std::filesystem::create_directories(out_dir);
  RunAnalysisReport report;
  if (sources.timeseries != nullptr) {
    report.summary = summarise_timeseries(*sources.timeseries, c);
    if (!report.summary->note.empty()) report.notes.push_back(report.summary->note);
    for (std::string& n : standard_error_notes(*report.summary))
      report.notes.push_back(std::move(n));
    write_summary_csv(out_dir + "/summary.csv", *report.summary);
  } else {
    report.notes.emplace_back("no time series: pressure drop and bed height not summarised");
  }

  std::vector<std::size_t> chosen;
  for (std::size_t f = 0; f < sources.rod_frame_times.size(); ++f) {
    const double t = sources.rod_frame_times[f];
    if (t >= c.time.average_start && t <= c.time.end + 1e-12) chosen.push_back(f);
  }
  if (chosen.empty() && !sources.rod_frame_times.empty()) {
    report.notes.emplace_back("no rod snapshot inside the measuring window: all snapshots used");
    for (std::size_t f = 0; f < sources.rod_frame_times.size(); ++f) chosen.push_back(f);
  }
  if (chosen.empty()) {
    report.notes.emplace_back("no rod snapshots: maps, orientation and coordination not computed");
    return report;
  }

  FrameAnalysis frames(c, settings);
  RodFrame last;
  for (const std::size_t f : chosen) {
    last = sources.load_rod_frame(f);
    frames.add(last);
  }
  frames.write(out_dir);
  report.frames_used = frames.frames();
  report.frames_from = sources.rod_frame_times[chosen.front()];
  report.frames_to = sources.rod_frame_times[chosen.back()];

  const Grid grid(c.gas.cells, c.domain);
  std::optional<std::vector<double>> eps;
  if (sources.gas_voidage) eps = sources.gas_voidage(last.time);
  if (eps && eps->size() == grid.cells()) {
    write_snapshot_tables(out_dir, last, grid, *eps, "gas");
  } else {
    write_snapshot_tables(out_dir, last, grid, voidage_from_rods(view_of(last), grid), "rods");
  }
  return report;
}

}  // namespace rodbed::analysis
