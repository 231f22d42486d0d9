#include "rodbed/analysis/orientation_fractions.hpp"

#include <cmath>
#include <limits>

#include "rodbed/analysis/csv_table.hpp"

namespace rodbed::analysis {

void OrientationFractions::add(double time, const std::vector<FrontWallRod>& side,
                               const std::vector<FrontWallRod>& centre) {
  Frame f;
  f.time = time;
  const auto count = [](const std::vector<FrontWallRod>& rods, Counts& c) {
    for (const FrontWallRod& r : rods) {
      c.rods += 1;
      if (std::abs(r.alpha_deg) < kStandingDeg) c.standing += 1;
      if (std::abs(r.alpha_deg) > kLyingDeg) c.lying += 1;
    }
  };
  count(side, f.groups[1]);
  count(centre, f.groups[2]);
  f.groups[0] = {f.groups[1].rods + f.groups[2].rods, f.groups[1].standing + f.groups[2].standing,
                 f.groups[1].lying + f.groups[2].lying};
  frames_.push_back(f);
}

OrientationShare OrientationFractions::share(std::size_t group, bool standing) const {
  std::vector<double> series;
  for (const Frame& f : frames_) {
    const Counts& c = f.groups[group];
    if (c.rods > 0) series.push_back((standing ? c.standing : c.lying) / c.rods);
  }
  OrientationShare s;
  if (series.empty()) {
    s.mean = std::numeric_limits<double>::quiet_NaN();
    s.error.standard_error = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  for (const double v : series) s.mean += v / static_cast<double>(series.size());
  s.error = batch_means_error(series);
  return s;
}

OrientationShare OrientationFractions::standing(std::size_t group) const {
  return share(group, true);
}

OrientationShare OrientationFractions::lying(std::size_t group) const {
  return share(group, false);
}

void OrientationFractions::write_frames(const std::string& path) const {
  std::vector<std::string> names{"time_s"};
  for (const char* g : kOrientationGroups) {
    for (const char* what : {"rods_", "standing_", "lying_"})
      names.push_back(what + std::string(g));
  }
  CsvWriter w(path, names);
  for (const Frame& f : frames_) {
    std::vector<double> row{f.time};
    for (const Counts& c : f.groups) {
      row.push_back(c.rods);
      row.push_back(c.standing);
      row.push_back(c.lying);
    }
    w.row(row);
  }
  w.close();
}

void OrientationFractions::write_shares(const std::string& path) const {
  CsvWriter w(path, {"group_index", "frames", "rods_per_frame", "standing_share", "standing_se",
                     "lying_share", "lying_se", "se_reliable"});
  for (std::size_t g = 0; g < kOrientationGroups.size(); ++g) {
    double rods = 0;
    for (const Frame& f : frames_) rods += f.groups[g].rods;
    const OrientationShare st = standing(g), ly = lying(g);
    const double n = static_cast<double>(frames_.size());
    w.row({static_cast<double>(g), n, n > 0 ? rods / n : 0.0, st.mean, st.error.standard_error,
           ly.mean, ly.error.standard_error, st.error.reliable && ly.error.reliable ? 1.0 : 0.0});
  }
  w.close();
}

}  // namespace rodbed::analysis
