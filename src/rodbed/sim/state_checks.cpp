#include "rodbed/sim/state_checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {

namespace {

void check_species(const std::string& path, const ParticleStore& ps, const Case& c) {
  if (ps.shapes.size() != c.particles.size())
    throw InputError(path, "/shapes",
                     fmt::format("the checkpoint has {} rod species, the case {} has {}",
                                 ps.shapes.size(), c.source_file, c.particles.size()));
  std::vector<long long> count(c.particles.size(), 0);
  for (std::size_t i = 0; i < ps.n_owned; ++i) ++count[static_cast<std::size_t>(ps.shape[i])];
  for (std::size_t s = 0; s < c.particles.size(); ++s) {
    const ParticleSpec& want = c.particles[s];
    const RodShape made = RodShape::make(want.name, want.diameter, want.length, want.density);
    const RodShape& have = ps.shapes[s];
    // Sizes written from the same case read back bit for bit; 1e-12 m allows nothing more
    // than the last digit of a hand-edited case.
    if (std::abs(have.radius - made.radius) > 1e-12 ||
        std::abs(have.shaft_length - made.shaft_length) > 1e-12)
      throw InputError(path, fmt::format("/shapes (species {})", s),
                       fmt::format("rods of diameter {:g} m and length {:g} m, the case {} has "
                                   "particles[{}] of diameter {:g} m and length {:g} m",
                                   2 * have.radius, have.total_length(), c.source_file, s,
                                   want.diameter, want.length));
    if (count[s] != want.count)
      throw InputError(path, "/particles/shape",
                       fmt::format("{} rods of species {} ('{}'), the case {} has "
                                   "particles[{}].count = {}",
                                   count[s], s, want.name, c.source_file, s, want.count));
  }
}

// The guard's criterion (sim/guards.cpp): a centre more than one radius outside the box is lost.
void check_inside_box(const std::string& path, const ParticleStore& ps, const Case& c) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& x = ps.position[i];
    const double r = ps.shapes[static_cast<std::size_t>(ps.shape[i])].radius;
    for (int d = 0; d < 3; ++d)
      if (x[d] < -r || x[d] > c.domain[d] + r)
        throw InputError(path, "/particles/position",
                         fmt::format("rod {} at ({:.4g}, {:.4g}, {:.4g}) m is outside the "
                                     "domain {:.4g} x {:.4g} x {:.4g} m of {}",
                                     ps.id[i], x[0], x[1], x[2], c.domain[0], c.domain[1],
                                     c.domain[2], c.source_file));
  }
}

void check_walls(const std::string& path, const std::vector<ContactRecord>& contacts,
                 std::size_t n_walls) {
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (contacts[k].id_j < 0 && static_cast<std::size_t>(contacts[k].wall) >= n_walls)
      throw InputError(path, "/contacts/wall",
                       fmt::format("contact {} is with wall {}, the case has {} walls", k,
                                   contacts[k].wall, n_walls));
}

void check_gas_grid(const std::string& path, const Checkpoint& ck, const Case& c) {
  if (!c.gas.enabled) {
    if (ck.gas)
      throw InputError(path, "/gas",
                       fmt::format("the checkpoint holds a gas state but {} has gas.enabled: "
                                   "false (its gas would be dropped); continue with the case "
                                   "the run was started with",
                                   c.source_file));
    return;
  }
  if (!ck.gas)
    throw InputError(
        path, "/gas",
        fmt::format("the checkpoint has no gas state but {} has gas.enabled: true", c.source_file));
  const Grid& g = ck.gas->grid;
  const std::array<int, 3> want = c.gas.cells;
  bool same = g.n == want;
  for (int d = 0; d < 3; ++d)
    same = same && std::abs(g.length[d] - c.domain[d]) <= 1e-12 * c.domain[d];
  if (!same)
    throw InputError(
        path, "/gas/cells",
        fmt::format("a gas grid of {} x {} x {} cells over {:.4g} x {:.4g} x {:.4g} "
                    "m, the case {} has {} x {} x {} cells over {:.4g} x {:.4g} x "
                    "{:.4g} m",
                    g.n[0], g.n[1], g.n[2], g.length[0], g.length[1], g.length[2], c.source_file,
                    want[0], want[1], want[2], c.domain[0], c.domain[1], c.domain[2]));
}

// In whole gas steps, as the run loop counts (run_driver.cpp).
void check_time_left(const std::string& path, const Checkpoint& ck, const Case& c) {
  const double macro = c.time.gas_step;
  if (std::llround(ck.meta.time / macro) >= std::llround(c.time.end / macro))
    throw InputError(
        path, "/meta/time",
        fmt::format("the run's state is at t = {:g} s, at or past time.end = {:g} s "
                    "of {}: nothing is left to run (set a later time.end, e.g. "
                    "--set time.end={:g})",
                    ck.meta.time, c.time.end, c.source_file, ck.meta.time + c.time.end));
}

}  // namespace

std::string state_kind_of(const Checkpoint& ck) {
  const auto it = ck.meta.extra_text.find("state_kind");
  return it == ck.meta.extra_text.end() ? kStateRun : it->second;
}

void check_state_fits_case(const std::string& path, const Checkpoint& ck, const Case& c,
                           std::size_t n_walls) {
  const std::string kind = state_kind_of(ck);
  if (kind != kStatePacked && kind != kStateRun)
    throw InputError(path, "/meta/text/state_kind",
                     fmt::format("'{}', expected '{}' or '{}'", kind, kStatePacked, kStateRun));
  check_species(path, ck.particles, c);
  check_inside_box(path, ck.particles, c);
  check_walls(path, ck.contacts, n_walls);
  if (kind == kStateRun) {
    check_gas_grid(path, ck, c);
    check_time_left(path, ck, c);
  }
}

}  // namespace rodbed
