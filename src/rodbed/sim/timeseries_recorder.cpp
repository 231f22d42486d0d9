#include "rodbed/sim/timeseries_recorder.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/analysis/rod_view.hpp"
#include "rodbed/analysis/solids_profile.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"

namespace rodbed {

namespace {

// Rows of an existing time series up to time t (a continued run rewrites what came after).
std::vector<std::vector<double>> read_rows_until(const std::string& path, double t,
                                                 const std::vector<std::string>& columns) {
  std::vector<std::vector<double>> rows;
  if (!std::filesystem::exists(path)) return rows;
  const analysis::CsvTable table = analysis::read_csv(path);
  if (table.names != columns)
    throw InputError(
        fmt::format("{}: its columns are not the {} this version writes; continue "
                    "into a new --out folder",
                    path, columns.size()));
  for (std::size_t r = 0; r < table.rows() && table.columns[0][r] <= t + 1e-12; ++r) {
    std::vector<double> row(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = table.columns[c][r];
    rows.push_back(std::move(row));
  }
  return rows;
}

// The earlier rows of a continued run: those up to the checkpoint replace the file in one
// atomic step (a full disk leaves it as it was), so that the run can append after them.
std::vector<std::vector<double>> keep_rows_until(const std::string& path, double t) {
  const auto& columns = TimeSeriesRecorder::columns();
  std::vector<std::vector<double>> rows = read_rows_until(path, t, columns);
  std::string text;
  for (const auto& row : rows)
    text += TimeSeriesWriter::format_row(row, std::vector<bool>(row.size(), true));
  write_file_atomically(path, TimeSeriesWriter::header_of(columns) + "\n" + text);
  return rows;
}

}  // namespace

const std::vector<std::string>& TimeSeriesRecorder::columns() {
  static const std::vector<std::string> kColumns = {"time_s",
                                                    "pressure_drop_pa",
                                                    "bed_height_m",
                                                    "kinetic_energy_translational_j",
                                                    "kinetic_energy_rotational_j",
                                                    "contacts_particle",
                                                    "contacts_wall",
                                                    "max_overlap_fraction",
                                                    "coordination_mean",
                                                    "gas_pressure_iterations",
                                                    "gas_pressure_residual",
                                                    "gas_continuity_error",
                                                    "gas_max_cfl",
                                                    "fluid_force_on_rods_z_n"};
  return kColumns;
}

TimeSeriesRecorder::TimeSeriesRecorder(const Case& c, const std::string& path,
                                       std::optional<double> continued_from)
    : domain_(c.domain),
      profile_bin_(c.output.profile_bin),
      rows_(continued_from && Communicator::world().is_root()
                ? keep_rows_until(path, *continued_from)
                : std::vector<std::vector<double>>{}) {
  if (Communicator::world().is_root())
    writer_.emplace(
        path, columns(),
        continued_from ? TimeSeriesWriter::Mode::append : TimeSeriesWriter::Mode::truncate);
}

void TimeSeriesRecorder::record(const DemSystem& dem, const GasSolver* gas) {
  // Every quantity of the whole bed: this process's rods, summed over all processes.
  const Communicator& comm = dem.communicator();
  const DemStats st = dem.stats();
  const auto coordination = dem.coordination_numbers();
  double cn = 0;
  for (int k : coordination) cn += k;
  cn = comm.sum(cn) / static_cast<double>(std::max<std::size_t>(1, comm.sum(coordination.size())));
  const auto view = analysis::view_of(dem.particles());
  analysis::BedProfile profile = analysis::solids_fraction_profile(view, domain_, profile_bin_);
  comm.sum_in_place(profile.solids_fraction);
  profile.longest_rod = comm.max(profile.longest_rod);
  const double height = analysis::bed_height(profile);
  Vec3 fluid = Vec3::Zero();
  for (std::size_t i = 0; i < dem.particles().n_owned; ++i) fluid += dem.particles().fluid_force[i];
  fluid = comm.sum(fluid);
  const GasStepReport rep = gas ? gas->last_report() : GasStepReport{};
  std::vector<double> row = {dem.time(),
                             gas ? gas->pressure_drop() : std::nan(""),
                             height,
                             st.kinetic_translational,
                             st.kinetic_rotational,
                             static_cast<double>(st.contacts_particle),
                             static_cast<double>(st.contacts_wall),
                             st.max_overlap_fraction,
                             cn,
                             static_cast<double>(rep.pressure_iterations),
                             rep.pressure_residual,
                             rep.continuity_error,
                             rep.max_cfl,
                             fluid[2]};
  // The analysis sees the rows as written: a continued run reads the earlier ones back.
  for (double& v : row) v = TimeSeriesWriter::as_written(v);
  if (writer_) writer_->write_row(row);
  rows_.push_back(std::move(row));
}

}  // namespace rodbed
