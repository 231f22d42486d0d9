#include "rodbed/analysis/coordination.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

int layers_in_cutoff(double cutoff_radius, double layer_spacing, double depth) {
  if (!(cutoff_radius >= 0) || !(layer_spacing > 0)) {
    throw InputError("coordination: cut-off radius and layer spacing must be positive");
  }
  const int within = 1 + 2 * static_cast<int>(std::floor(cutoff_radius / layer_spacing + 1e-9));
  const int in_depth = std::max(1, static_cast<int>(std::floor(depth / layer_spacing + 1e-9)));
  return std::min(within, in_depth);
}

std::vector<SectionSample> coordination_by_section(const RodView& rods,
                                                   std::span<const std::int32_t> coordination,
                                                   const Vec3& domain, double time,
                                                   const CoordinationOptions& options) {
  if (coordination.size() != rods.size()) {
    throw InputError("coordination: one contact count per rod is needed");
  }
  if (rods.size() == 0) return {};
  const double h = options.section_height > 0 ? options.section_height : 0.5 * domain.x();
  const double d = rods.diameter(0);
  const int layers =
      layers_in_cutoff(options.cutoff_radius > 0 ? options.cutoff_radius : d,
                       options.layer_spacing > 0 ? options.layer_spacing : d, domain.y());
  const int n_sections = std::max(1, static_cast<int>(std::ceil(domain.z() / h - 1e-9)));
  std::vector<double> cn(static_cast<std::size_t>(n_sections), 0.0), vz(cn), count(cn);
  const bool has_velocity = rods.velocity.size() == rods.size();
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const int s =
        std::clamp(static_cast<int>(std::floor(rods.position[i].z() / h)), 0, n_sections - 1);
    cn[static_cast<std::size_t>(s)] += coordination[i];
    if (has_velocity) vz[static_cast<std::size_t>(s)] += rods.velocity[i].z();
    count[static_cast<std::size_t>(s)] += 1.0;
  }
  std::vector<SectionSample> out;
  for (int s = 0; s < n_sections; ++s) {
    const auto k = static_cast<std::size_t>(s);
    if (count[k] == 0) continue;
    SectionSample smp;
    smp.time = time;
    smp.section = s;
    smp.z_low = s * h;
    smp.z_high = std::min((s + 1) * h, domain.z());
    smp.rods = static_cast<std::size_t>(count[k]);
    smp.cn3d = cn[k] / count[k];
    smp.cn2d = smp.cn3d / layers;
    smp.vz = vz[k] / count[k];
    out.push_back(smp);
  }
  return out;
}

std::vector<SectionSummary> summarise_sections(const std::vector<SectionSample>& samples) {
  std::map<int, SectionSummary> by_section;
  std::map<int, std::vector<double>> frame_cn2d;
  for (const SectionSample& smp : samples) {
    SectionSummary& s = by_section[smp.section];
    s.section = smp.section;
    s.z_low = smp.z_low;
    s.z_high = smp.z_high;
    s.frames += 1;
    const auto n = static_cast<double>(smp.rods);
    s.rods_mean += n;
    s.cn3d += smp.cn3d * n;
    s.cn2d += smp.cn2d * n;
    s.vz += smp.vz * n;
    frame_cn2d[smp.section].push_back(smp.cn2d);
  }
  std::vector<SectionSummary> out;
  for (auto& [section, s] : by_section) {
    const double rods = s.rods_mean;
    s.cn3d /= rods;
    s.cn2d /= rods;
    s.vz /= rods;
    s.rods_mean /= static_cast<double>(s.frames);
    const std::vector<double>& f = frame_cn2d[section];
    double mean = 0, sq = 0;
    for (const double v : f) mean += v;
    mean /= static_cast<double>(f.size());
    for (const double v : f) sq += (v - mean) * (v - mean);
    s.cn2d_frame_std = std::sqrt(sq / static_cast<double>(f.size()));
    out.push_back(s);
  }
  return out;
}

}  // namespace rodbed::analysis
