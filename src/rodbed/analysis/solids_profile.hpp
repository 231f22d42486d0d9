// The width- and depth-averaged solids-fraction profile phi_s(z) of a bed, and the bed height
// taken from it as the height of the steepest fall of phi_s (Mahajan et al. 2018, section 7.2:
// "the maximum gradient in particle density"; docs/model.md section 17).
#pragma once

#include <vector>

#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

struct BedProfile {
  double bin = 0;                       // bin height (m); bin k covers [k bin, (k+1) bin)
  double longest_rod = 0;               // largest L_p among the rods binned (m)
  std::vector<double> solids_fraction;  // rod volume in the bin / (L_x L_y bin)
  [[nodiscard]] double z_centre(std::size_t k) const {
    return (static_cast<double>(k) + 0.5) * bin;
  }
};

// Bins the rods' volume by height over [0, domain.z]. The bin is adjusted to tile the domain
// height (n = round(L_z / bin) bins). Each rod is cut into thin slices along its axis (disks of
// the local cross-section, caps included); a slice's volume is spread over the heights its disk
// covers, so a rod lying flat fills the d_p it spans and an upright one its full length.
BedProfile solids_fraction_profile(const RodView& rods, const Vec3& domain, double bin);

struct BedHeightOptions {
  int smoothing_passes = 1;  // passes of a 1-2-1 filter before differentiating
  // Gradients below this height are ignored: the dense first layer on the distributor gives a
  // steep step of its own. Negative: twice the longest rod, or the height below which half the
  // solids lie if that is lower (a shallow bed's surface is then still found).
  double min_height = -1.0;
};

// h = argmax_z(-d phi_s / dz) above options.min_height, refined inside the bin by a parabola
// through the three largest gradients. 0 for an empty profile.
double bed_height(const BedProfile& profile, const BedHeightOptions& options = {});

// The height below which `fraction` (0 < fraction <= 1) of the profile's solids lie, linear
// within a bin. Unlike bed_height() it moves smoothly with a rising slug instead of jumping
// between the slug's top and the layer left on the distributor. 0 for an empty profile.
double solids_height(const BedProfile& profile, double fraction);

// Mean of phi_s over [0, height]: the bed's mean solids fraction.
double mean_solids_fraction_below(const BedProfile& profile, double height);

// The 1-2-1 filter applied `passes` times; end values are mirrored.
std::vector<double> smooth_121(std::vector<double> values, int passes);

}  // namespace rodbed::analysis
