// Everything measured on the rod snapshots of a measuring window, accumulated frame by frame
// and written as CSV tables into an output folder (the inputs of tools/plot_*.py):
//   mass_flux.csv              Eq. 32 maps on the front-view grid of the gas cells (Figs 17-18)
//   orientation_pdf.csv        Eq. 33 for front-wall rods: all, near a side wall (centre within
//                              one rod length L_p of it), the centre, and by height section
//   orientation_frames.csv     per frame: front-wall rods standing and lying, by group
//   orientation_shares.csv     the window's standing and lying shares with their SE
//   coalignment.csv            S(r) for all, side and centre front-wall rods (Fig. 21)
//   coordination_sections.csv  CN (3D and 2D) and v_z per section of half the bed width
//   coordination_frames.csv    the same per frame (the points of Figs 23-24)
//   solids_profile.csv         the time-averaged phi_s(z)
//   bed_height_frames.csv      per frame: the paper's bed height (steepest fall of phi_s) and
//                              the height below which solids_height_fraction of the solids lie
#pragma once

#include <string>
#include <vector>

#include "rodbed/analysis/coalignment.hpp"
#include "rodbed/analysis/coordination.hpp"
#include "rodbed/analysis/front_wall.hpp"
#include "rodbed/analysis/mass_flux.hpp"
#include "rodbed/analysis/orientation_fractions.hpp"
#include "rodbed/analysis/orientation_pdf.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::analysis {

struct FrameAnalysisSettings {
  FrontWallCriteria front_wall;
  CoordinationOptions coordination;
  int orientation_bins = 36;  // 5 degrees
  double coalignment_range_rod_lengths = 2.0;
  int coalignment_bins = 24;
  double solids_height_fraction = 0.95;
};

class FrameAnalysis {
 public:
  explicit FrameAnalysis(const Case& c, const FrameAnalysisSettings& settings = {});
  void add(const RodFrame& frame);
  [[nodiscard]] std::size_t frames() const { return frames_; }
  // Writes the tables listed above into DIR (which must exist).
  void write(const std::string& dir) const;

 private:
  struct Group {
    std::string name;
    OrientationHistogram pdf;
  };
  Case case_;
  FrameAnalysisSettings settings_;
  double side_band_ = 0;       // m, distance from a side wall counted as "side"
  double section_height_ = 0;  // m
  FluxMapAccumulator flux_;
  std::vector<Group> orientation_;  // all, side, centre, then one per height section
  OrientationFractions shares_;
  CoalignmentAccumulator align_all_, align_side_, align_centre_;
  std::vector<SectionSample> sections_;
  std::vector<double> profile_sum_;
  struct FrameHeights {
    double time, max_gradient, solids;
  };
  std::vector<FrameHeights> heights_;
  double profile_bin_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace rodbed::analysis
