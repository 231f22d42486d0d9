// Time-averaged solids mass flux and particle velocity in the front view (Mahajan et al. 2018,
// Eq. 32: <phi_m> = <v rho_p (1 - eps)>, per cell, v the mean velocity of the rods in the cell).
#pragma once

#include <span>
#include <vector>

#include "rodbed/analysis/front_view_grid.hpp"
#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

struct FluxMaps {
  FrontViewGrid grid;
  std::size_t frames = 0;
  std::vector<double> solids_fraction;           // <1 - eps>, depth-averaged
  std::vector<double> mass_flux_x, mass_flux_z;  // <phi_m> (kg/m^2/s)
  // Mean velocity of the rods seen in the cell over all frames (the PIV-like map); 0 where
  // no rod was ever seen (rod_samples = 0).
  std::vector<double> velocity_x, velocity_z;
  std::vector<double> rod_samples;  // rod-frames counted per cell
};

// Accumulates frames one at a time (snapshots can be large; none is kept). A rod belongs to the
// cell of its centre. Per frame, (1 - eps) v is the cell's volume-weighted mean rod velocity
// times its solids fraction, i.e. sum(V_i v_i) / V_cell, so rho_p (1 - eps) v = sum(m_i v_i) /
// V_cell, which also holds for mixtures of rod densities.
class FluxMapAccumulator {
 public:
  // density_by_shape[s]: rod density of shape index s (kg/m^3).
  FluxMapAccumulator(const FrontViewGrid& grid, std::vector<double> density_by_shape);
  void add(const RodView& rods);
  [[nodiscard]] FluxMaps result() const;

 private:
  FrontViewGrid grid_;
  std::vector<double> density_;
  std::size_t frames_ = 0;
  std::vector<double> solids_, flux_x_, flux_z_, vel_x_, vel_z_, count_;
};

}  // namespace rodbed::analysis
