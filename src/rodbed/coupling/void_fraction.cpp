#include "rodbed/coupling/void_fraction.hpp"

#include <algorithm>
#include <numeric>

namespace rodbed {

VoidFraction::VoidFraction(const std::vector<RodShape>& shapes) {
  patterns_.reserve(shapes.size());
  for (const RodShape& s : shapes)
    patterns_.push_back(SatellitePattern::of_rod(s.radius, s.shaft_length));
}

void VoidFraction::deposit(const ParticleStore& ps, GasFields& fields) {
  const Grid& g = fields.grid;
  const std::size_t n = ps.n_owned;
  pos_.resize(n * kSatellites);
  cell_.resize(n * kSatellites);
  solids_.assign(g.cells(), 0.0);
  momentum_.assign(g.cells(), Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const auto sh = static_cast<std::size_t>(ps.shape[i]);
    const SatellitePattern& p = patterns_[sh];
    const double share = ps.shapes[sh].volume / kSatellites;
    const Mat3 rot = ps.orientation[i].toRotationMatrix();
    for (int k = 0; k < kSatellites; ++k) {
      const Vec3 r = rot * p.body[static_cast<std::size_t>(k)];
      const Vec3 x = ps.position[i] + r;
      // Points outside the box go to the nearest cell (clamped first, so that a rod far
      // outside cannot overflow the integer cell index).
      const auto c = g.locate(x.cwiseMax(Vec3::Zero()).cwiseMin(g.length));
      const std::size_t ci = g.index(c[0], c[1], c[2]);
      pos_[slot(i, k)] = x;
      cell_[slot(i, k)] = static_cast<std::uint32_t>(ci);
      solids_[ci] += share;
      // the satellite moves with the rigid rod: v + omega x r (docs/model.md section 6)
      momentum_[ci] += share * (ps.velocity[i] + ps.omega[i].cross(r));
    }
  }
  const double vc = g.cell_volume();
  for (std::size_t c = 0; c < g.cells(); ++c) {
    fields.voidage[c] = 1.0 - solids_[c] / vc;
    fields.solids_velocity[c] = solids_[c] > 0 ? Vec3(momentum_[c] / solids_[c]) : Vec3::Zero();
  }
}

double VoidFraction::total_solids_volume() const {
  return std::accumulate(solids_.begin(), solids_.end(), 0.0);
}

}  // namespace rodbed
