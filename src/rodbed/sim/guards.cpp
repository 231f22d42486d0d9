#include "rodbed/sim/guards.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rodbed {

namespace {

std::optional<std::string> local_non_finite_rod(const ParticleStore& ps) {
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (!ps.position[i].allFinite() || !ps.velocity[i].allFinite() || !ps.omega[i].allFinite())
      return fmt::format("rod {} has a non-finite position, velocity or angular velocity",
                         ps.id[i]);
  return std::nullopt;
}

// A rod may touch a wall with a small overlap; beyond one radius past the box it is lost.
std::optional<std::string> local_rod_outside(const Case& c, const ParticleStore& ps) {
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const Vec3& x = ps.position[i];
    const double r = ps.shapes[static_cast<std::size_t>(ps.shape[i])].radius;
    for (int d = 0; d < 3; ++d)
      if (x[d] < -r || x[d] > c.domain[d] + r)
        return fmt::format("rod {} left the domain: centre at ({:.4g}, {:.4g}, {:.4g}) m", ps.id[i],
                           x[0], x[1], x[2]);
  }
  return std::nullopt;
}

}  // namespace

// Each check is decided over all processes (every process takes the same branch), so a rod
// that trips a guard on one process stops them all with one message.
std::optional<std::string> find_non_finite_rod(const DemSystem& dem) {
  return dem.communicator().first_message(local_non_finite_rod(dem.particles()));
}

std::optional<std::string> find_state_problem(const Case& c, const DemSystem& dem) {
  if (auto problem = find_non_finite_rod(dem)) return problem;
  if (auto problem = dem.communicator().first_message(local_rod_outside(c, dem.particles())))
    return problem;
  const DemStats st = dem.stats();  // global maxima
  if (st.max_overlap_fraction > c.guards.max_overlap)
    return fmt::format(
        "largest overlap {:.3g} of the diameter exceeds guards.max_overlap = {:.3g}; "
        "the DEM step may be too large for the impact speeds",
        st.max_overlap_fraction, c.guards.max_overlap);
  return std::nullopt;
}

}  // namespace rodbed
