#include "rodbed/analysis/mass_flux.hpp"

#include <string>

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

FluxMapAccumulator::FluxMapAccumulator(const FrontViewGrid& grid,
                                       std::vector<double> density_by_shape)
    : grid_(grid), density_(std::move(density_by_shape)) {
  if (grid_.nx < 1 || grid_.nz < 1 || !(grid_.cell_volume() > 0)) {
    throw InputError("mass flux: the front-view grid is empty");
  }
  const std::size_t n = grid_.cells();
  solids_.assign(n, 0.0);
  flux_x_.assign(n, 0.0);
  flux_z_.assign(n, 0.0);
  vel_x_.assign(n, 0.0);
  vel_z_.assign(n, 0.0);
  count_.assign(n, 0.0);
}

void FluxMapAccumulator::add(const RodView& rods) {
  if (rods.velocity.size() != rods.size()) {
    throw InputError("mass flux: the frame carries no rod velocities");
  }
  const double cell_volume = grid_.cell_volume();
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const std::size_t s = rods.shape.empty() ? 0 : static_cast<std::size_t>(rods.shape[i]);
    if (s >= density_.size()) {
      throw InputError("mass flux: rod shape index " + std::to_string(s) + " has no density");
    }
    // The rod's whole volume goes to the cell of its centre, not spread by satellites: the
    // front-view map counts rods as a camera does, so the flux and the velocity map of a cell
    // are made of the same rods (rho (1 - eps) v = sum(m v) / V_cell over them).
    const std::size_t c = grid_.locate(rods.position[i].x(), rods.position[i].z());
    const double v = rods.volume(i);
    const Vec3& u = rods.velocity[i];
    solids_[c] += v / cell_volume;
    flux_x_[c] += density_[s] * v * u.x() / cell_volume;
    flux_z_[c] += density_[s] * v * u.z() / cell_volume;
    vel_x_[c] += u.x();
    vel_z_[c] += u.z();
    count_[c] += 1.0;
  }
  ++frames_;
}

FluxMaps FluxMapAccumulator::result() const {
  FluxMaps m;
  m.grid = grid_;
  m.frames = frames_;
  const double per_frame = frames_ > 0 ? 1.0 / static_cast<double>(frames_) : 0.0;
  const std::size_t n = grid_.cells();
  m.solids_fraction.resize(n);
  m.mass_flux_x.resize(n);
  m.mass_flux_z.resize(n);
  m.velocity_x.resize(n);
  m.velocity_z.resize(n);
  m.rod_samples = count_;
  for (std::size_t c = 0; c < n; ++c) {
    m.solids_fraction[c] = solids_[c] * per_frame;
    m.mass_flux_x[c] = flux_x_[c] * per_frame;
    m.mass_flux_z[c] = flux_z_[c] * per_frame;
    m.velocity_x[c] = count_[c] > 0 ? vel_x_[c] / count_[c] : 0.0;
    m.velocity_z[c] = count_[c] > 0 ? vel_z_[c] / count_[c] : 0.0;
  }
  return m;
}

}  // namespace rodbed::analysis
