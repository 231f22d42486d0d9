// Per frame, the shares of the front-wall rods that stand (|alpha| < 30 deg from the vertical)
// and that lie (|alpha| > 60 deg), for all of them, those near a side wall and those in the
// centre: a time series whose batch means give the standard error of the window's shares
// (docs/model.md section 16), which the time-averaged PDF (Eq. 33) alone does not. A uniform
// distribution of alpha gives 1/3 for each share.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rodbed/analysis/batch_means.hpp"
#include "rodbed/analysis/front_wall.hpp"

namespace rodbed::analysis {

inline constexpr double kStandingDeg = 30.0, kLyingDeg = 60.0;
inline constexpr std::array<const char*, 3> kOrientationGroups{"all", "side", "centre"};

struct OrientationShare {
  double mean = 0;  // mean over the frames that hold rods of the group
  MeanError error;  // of that mean, from the batch means of the per-frame shares
};

class OrientationFractions {
 public:
  void add(double time, const std::vector<FrontWallRod>& side,
           const std::vector<FrontWallRod>& centre);
  [[nodiscard]] std::size_t frames() const { return frames_.size(); }
  [[nodiscard]] OrientationShare standing(std::size_t group) const;
  [[nodiscard]] OrientationShare lying(std::size_t group) const;
  // orientation_frames.csv: time, then rods, standing and lying per group.
  void write_frames(const std::string& path) const;
  // orientation_shares.csv: per group, frames, rods per frame, and each share with its SE.
  void write_shares(const std::string& path) const;

 private:
  struct Counts {
    double rods = 0, standing = 0, lying = 0;
  };
  struct Frame {
    double time = 0;
    std::array<Counts, 3> groups;
  };
  [[nodiscard]] OrientationShare share(std::size_t group, bool standing) const;
  std::vector<Frame> frames_;
};

}  // namespace rodbed::analysis
