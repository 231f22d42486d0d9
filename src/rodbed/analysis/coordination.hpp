// Coordination number by height section against the section's mean vertical rod velocity
// (Mahajan et al. 2018, section 7.6 and Figs 22-24).
//
// The 2D value compared with particle tracking through the front wall is the 3D number divided
// by the number of particle layers within the cut-off radius (seed, section 7.6). The seed does
// not give the cut-off or the layer spacing; here a layer is one rod diameter thick (rods lie
// mostly parallel to the front wall, so they stack in the depth y one d_p apart) and the layers
// within the cut-off are the rod's own layer plus floor(r_c / spacing) on either side, capped
// by the number of layers the bed depth holds:
//   n_layers = min(1 + 2 floor(r_c / s), max(1, floor(L_y / s))).
// With the defaults r_c = s = d_p (the centre distance of two touching parallel rods) a rod
// touches rods of its own layer and the one in front of and behind it: n_layers = 3.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

struct CoordinationOptions {
  double section_height = -1;  // m; <= 0: half the bed width (seed, section 7.6)
  double cutoff_radius = -1;   // r_c (m); <= 0: the first rod's diameter
  double layer_spacing = -1;   // s (m); <= 0: the first rod's diameter
};

int layers_in_cutoff(double cutoff_radius, double layer_spacing, double depth);

struct SectionSample {
  double time = 0;
  int section = 0;  // from the bottom, section k covers [k h_s, (k+1) h_s)
  double z_low = 0, z_high = 0;
  std::size_t rods = 0;
  double cn3d = 0;  // mean over the section's rods
  double cn2d = 0;  // cn3d / n_layers
  double vz = 0;    // mean vertical velocity (m/s)
};

// One sample per section that holds rods. coordination[i] = contacts of rod i.
std::vector<SectionSample> coordination_by_section(const RodView& rods,
                                                   std::span<const std::int32_t> coordination,
                                                   const Vec3& domain, double time,
                                                   const CoordinationOptions& options = {});

struct SectionSummary {
  int section = 0;
  double z_low = 0, z_high = 0;
  std::size_t frames = 0;
  double rods_mean = 0;               // rods per frame
  double cn3d = 0, cn2d = 0, vz = 0;  // means over all rod samples
  double cn2d_frame_std = 0;          // spread of the per-frame means
};

std::vector<SectionSummary> summarise_sections(const std::vector<SectionSample>& samples);

}  // namespace rodbed::analysis
