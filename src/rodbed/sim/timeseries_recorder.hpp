// The time series of `rodbed run` (OUT/timeseries.csv): its columns, one row per sample of the
// rods and the gas, and the rows of an earlier run that a continued run keeps. The rows are
// also kept in memory, as written, for the summary of the measuring window.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/timeseries_writer.hpp"

namespace rodbed {

class TimeSeriesRecorder {
 public:
  // The columns, in the order of the file.
  [[nodiscard]] static const std::vector<std::string>& columns();

  // A new run starts PATH afresh. A run continued from time CONTINUED_FROM keeps the earlier
  // rows up to that time and appends after them; throws InputError when the file has other
  // columns (another rodbed version), which would be overwritten.
  TimeSeriesRecorder(const Case& c, const std::string& path, std::optional<double> continued_from);

  // Writes the row of the present state (GAS null: a run without gas).
  void record(const DemSystem& dem, const GasSolver* gas);

  // Every row of the run so far (a continued run's earlier ones included), as a reader of the
  // file gets them back.
  [[nodiscard]] const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  Vec3 domain_;             // the bed height's solids-fraction profile: its box
  double profile_bin_ = 0;  // and its bin height (m)
  std::vector<std::vector<double>> rows_;
  std::optional<TimeSeriesWriter> writer_;  // on the first process only: one file
};

}  // namespace rodbed
