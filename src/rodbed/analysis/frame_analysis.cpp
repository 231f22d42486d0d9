#include "rodbed/analysis/frame_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rodbed/analysis/contact_count.hpp"
#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/analysis/solids_profile.hpp"

#include <fmt/format.h>

namespace rodbed::analysis {

namespace {

std::vector<double> densities(const Case& c) {
  std::vector<double> d;
  for (const ParticleSpec& p : c.particles) d.push_back(p.density);
  if (d.empty()) d.push_back(0.0);
  return d;
}

double longest_rod(const Case& c) {
  double l = 0;
  for (const ParticleSpec& p : c.particles) l = std::max(l, p.length);
  return l > 0 ? l : 6e-3;
}

FrontViewGrid front_grid(const Case& c) {
  return {c.gas.cells[0], c.gas.cells[2], c.domain.x(), c.domain.z(), c.domain.y()};
}

std::string section_name(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "z_%.3f_%.3f", lo, hi);
  return buf;
}

}  // namespace

FrameAnalysis::FrameAnalysis(const Case& c, const FrameAnalysisSettings& settings)
    : case_(c),
      settings_(settings),
      side_band_(longest_rod(c)),
      section_height_(settings.coordination.section_height > 0
                          ? settings.coordination.section_height
                          : 0.5 * c.domain.x()),
      flux_(front_grid(c), densities(c)),
      align_all_(settings.coalignment_range_rod_lengths * longest_rod(c),
                 settings.coalignment_bins),
      align_side_(settings.coalignment_range_rod_lengths * longest_rod(c),
                  settings.coalignment_bins),
      align_centre_(settings.coalignment_range_rod_lengths * longest_rod(c),
                    settings.coalignment_bins) {
  for (const char* name : {"all", "side", "centre"}) {
    orientation_.push_back({name, OrientationHistogram(settings.orientation_bins)});
  }
  const int n_sections =
      std::max(1, static_cast<int>(std::ceil(c.domain.z() / section_height_ - 1e-9)));
  for (int s = 0; s < n_sections; ++s) {
    orientation_.push_back(
        {section_name(s * section_height_, std::min((s + 1) * section_height_, c.domain.z())),
         OrientationHistogram(settings.orientation_bins)});
  }
  profile_bin_ = c.output.profile_bin;
}

void FrameAnalysis::add(const RodFrame& frame) {
  const RodView rods = view_of(frame);
  flux_.add(rods);

  const std::vector<FrontWallRod> wall = front_wall_rods(rods, settings_.front_wall);
  std::vector<FrontWallRod> side, centre;
  const auto n_sections = static_cast<int>(orientation_.size()) - 3;
  for (const FrontWallRod& r : wall) {
    const bool near_side = std::min(r.x, case_.domain.x() - r.x) < side_band_;
    (near_side ? side : centre).push_back(r);
    orientation_[0].pdf.add(r.alpha_deg);
    orientation_[near_side ? 1 : 2].pdf.add(r.alpha_deg);
    const int s =
        std::clamp(static_cast<int>(std::floor(r.z / section_height_)), 0, n_sections - 1);
    orientation_[3 + static_cast<std::size_t>(s)].pdf.add(r.alpha_deg);
  }
  shares_.add(frame.time, side, centre);
  align_all_.add(wall);
  align_side_.add(side);
  align_centre_.add(centre);

  const std::vector<std::int32_t> cn =
      frame.coordination.size() == frame.size() ? frame.coordination : count_contacts(rods);
  CoordinationOptions opts = settings_.coordination;
  opts.section_height = section_height_;
  const auto samples = coordination_by_section(rods, cn, case_.domain, frame.time, opts);
  sections_.insert(sections_.end(), samples.begin(), samples.end());

  const BedProfile profile = solids_fraction_profile(rods, case_.domain, profile_bin_);
  if (profile_sum_.empty()) profile_sum_.assign(profile.solids_fraction.size(), 0.0);
  for (std::size_t k = 0; k < profile_sum_.size(); ++k)
    profile_sum_[k] += profile.solids_fraction[k];
  profile_bin_ = profile.bin;
  heights_.push_back(
      {frame.time, bed_height(profile), solids_height(profile, settings_.solids_height_fraction)});
  ++frames_;
}

void FrameAnalysis::write(const std::string& dir) const {
  {
    const FluxMaps m = flux_.result();
    CsvWriter w(dir + "/mass_flux.csv",
                {"x_m", "z_m", "solids_fraction", "mass_flux_x_kg_m2_s", "mass_flux_z_kg_m2_s",
                 "velocity_x_m_s", "velocity_z_m_s", "rod_samples"});
    for (int k = 0; k < m.grid.nz; ++k) {
      for (int i = 0; i < m.grid.nx; ++i) {
        const std::size_t c = m.grid.index(i, k);
        w.row({m.grid.x_centre(i), m.grid.z_centre(k), m.solids_fraction[c], m.mass_flux_x[c],
               m.mass_flux_z[c], m.velocity_x[c], m.velocity_z[c], m.rod_samples[c]});
      }
    }
    w.close();
  }
  {
    std::vector<std::string> names{"alpha_deg"};
    std::vector<std::vector<double>> pdfs;
    for (const Group& g : orientation_) {
      if (g.pdf.total() == 0 && g.name.rfind("z_", 0) == 0) continue;  // empty sections
      names.push_back("pdf_" + g.name);
      pdfs.push_back(g.pdf.pdf());
    }
    CsvWriter w(dir + "/orientation_pdf.csv", names);
    const OrientationHistogram& ref = orientation_[0].pdf;
    for (int b = 0; b < ref.bins(); ++b) {
      std::vector<double> row{ref.bin_centre_deg(b)};
      for (const auto& p : pdfs) row.push_back(p[static_cast<std::size_t>(b)]);
      w.row(row);
    }
    w.close();
    CsvWriter counts(dir + "/orientation_counts.csv", {"group_index", "rods"});
    for (std::size_t g = 0; g < orientation_.size(); ++g) {
      counts.row({static_cast<double>(g), orientation_[g].pdf.total()});
    }
    counts.close();
    shares_.write_frames(dir + "/orientation_frames.csv");
    shares_.write_shares(dir + "/orientation_shares.csv");
  }
  {
    CsvWriter w(dir + "/coalignment.csv",
                {"r_m", "S_all", "S_side", "S_centre", "pairs_all", "pairs_side", "pairs_centre"});
    const auto a = align_all_.correlation(), s = align_side_.correlation(),
               c = align_centre_.correlation();
    for (int b = 0; b < align_all_.bins(); ++b) {
      const auto k = static_cast<std::size_t>(b);
      w.row({align_all_.bin_centre(b), a[k], s[k], c[k], align_all_.pairs()[k],
             align_side_.pairs()[k], align_centre_.pairs()[k]});
    }
    w.close();
  }
  {
    CsvWriter w(dir + "/coordination_sections.csv",
                {"section", "z_low_m", "z_high_m", "frames", "rods_mean", "cn3d", "cn2d", "vz_m_s",
                 "cn2d_frame_std"});
    for (const SectionSummary& s : summarise_sections(sections_)) {
      w.row({static_cast<double>(s.section), s.z_low, s.z_high, static_cast<double>(s.frames),
             s.rods_mean, s.cn3d, s.cn2d, s.vz, s.cn2d_frame_std});
    }
    w.close();
    CsvWriter f(dir + "/coordination_frames.csv",
                {"time_s", "section", "z_mid_m", "rods", "cn3d", "cn2d", "vz_m_s"});
    for (const SectionSample& s : sections_) {
      f.row({s.time, static_cast<double>(s.section), 0.5 * (s.z_low + s.z_high),
             static_cast<double>(s.rods), s.cn3d, s.cn2d, s.vz});
    }
    f.close();
  }
  {
    CsvWriter w(
        dir + "/bed_height_frames.csv",
        {"time_s", "bed_height_max_gradient_m",
         fmt::format("bed_height_{:g}pct_solids_m", 100 * settings_.solids_height_fraction)});
    for (const FrameHeights& h : heights_) w.row({h.time, h.max_gradient, h.solids});
    w.close();
  }
  {
    CsvWriter w(dir + "/solids_profile.csv", {"z_m", "solids_fraction"});
    const double per_frame = frames_ > 0 ? 1.0 / static_cast<double>(frames_) : 0.0;
    for (std::size_t k = 0; k < profile_sum_.size(); ++k) {
      w.row({(static_cast<double>(k) + 0.5) * profile_bin_, profile_sum_[k] * per_frame});
    }
    w.close();
  }
}

}  // namespace rodbed::analysis
