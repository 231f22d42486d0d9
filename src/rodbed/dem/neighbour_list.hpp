// Verlet pair list of rods with a skin, built from a cell list, plus the per-rod list of walls
// in reach. Contact history (the tangential springs) is stored alongside the lists so the
// contact loop never looks anything up; at a rebuild it is carried over by global-ID pair.
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/dem/walls.hpp"

namespace rodbed {

// True when a cap centre (r -+ e) is farther than sqrt(limit2) from where it was at the build.
[[nodiscard]] inline bool caps_moved_beyond(const Vec3& r, const Vec3& e, const Vec3& cap_minus,
                                            const Vec3& cap_plus, double limit2) {
  return (r - e - cap_minus).squaredNorm() > limit2 || (r + e - cap_plus).squaredNorm() > limit2;
}

class NeighbourList {
 public:
  // Rebuilds the lists for the rods in `ps`: pairs whose shaft distance is below R_i + R_j +
  // skin, walls within R + skin of a cap centre. History is taken from `carry` (records keyed by
  // global IDs); records without a pair in the new list are dropped. Rods past ps.n_owned are
  // ghosts: a pair of two ghosts is never listed, nor are a ghost's walls.
  void build(const ParticleStore& ps, const std::vector<Wall>& walls, double skin, int threads,
             const std::vector<ContactRecord>& carry);
  // The current history as records (only springs that are non-zero or in contact).
  [[nodiscard]] std::vector<ContactRecord> records() const;
  // True when a cap centre of rod i (now at centre r, half axis e = h p) moved by more than
  // skin/2 since the build (then a contact could be missed: a shaft point moves no more than its
  // caps, so a gap changes by at most skin). The DEM step asks it while it moves the rods.
  [[nodiscard]] bool moved_beyond_skin(std::size_t i, const Vec3& r, const Vec3& e) const {
    return caps_moved_beyond(r, e, cap_minus_[i], cap_plus_[i], skin_limit2());
  }
  // The cap centres at the build, by rod index, and the squared displacement moved_beyond_skin()
  // allows (for the four-rods-at-a-time step, kick_drift.hpp).
  [[nodiscard]] const Vec3* caps_minus_at_build() const { return cap_minus_.data(); }
  [[nodiscard]] const Vec3* caps_plus_at_build() const { return cap_plus_.data(); }
  [[nodiscard]] double skin_limit2() const { return 0.25 * skin_ * skin_; }
  [[nodiscard]] bool built_for(const ParticleStore& ps) const {
    return built_ && ps.size() == built_ids_.size();
  }
  void invalidate() { built_ = false; }

  // After the rods were stored in slot order (ParticleStore::permute(order)): rod index = slot
  // from here on; the lists, history and touching flags (by slot) are unchanged.
  void renumber_rods_to_slots();
  // After ParticleStore::permute(gather) (rod k is the old rod gather[k]): the same lists.
  void renumber_rods(const std::vector<std::uint32_t>& gather);

  // The lists run over slots, not rod indices: slot a holds rod order[a], rod i sits in slot
  // slot[i]. Slots follow the cell grid of the build (within a cell, rods by global ID), so
  // rods near in space are near in memory and the contact loop finds its partners' data in
  // cache. The DEM step stores the rods themselves in this order at its rebuilds, so there
  // order and slot are the identity.
  std::vector<std::uint32_t> order;  // slot -> rod index
  std::vector<std::uint32_t> slot;   // rod index -> slot
  // Pair list in CSR form over slots: partners of slot a are partner[begin[a] .. begin[a+1]),
  // all slots b > a.
  std::vector<std::uint32_t> begin;
  std::vector<std::uint32_t> partner;
  std::vector<std::uint32_t> owner;    // the slot a of each pair (flat loops over pairs)
  std::vector<Vec3> history;           // delta_t of j relative to i, per pair
  std::vector<std::uint8_t> touching;  // overlap > 0 at the last step
  // Wall list in CSR form: walls in reach of slot a are wall[wall_begin[a] .. wall_begin[a+1]);
  // two history slots per entry (cap at -L/2, cap at +L/2).
  std::vector<std::uint32_t> wall_begin;
  std::vector<std::uint32_t> wall;
  std::vector<Vec3> wall_history;
  std::vector<std::uint8_t> wall_touching;

  [[nodiscard]] std::size_t builds() const { return builds_; }
  // The rods' positions and axes the last build was made from, by rod index.
  [[nodiscard]] const std::vector<Vec3>& positions_at_build() const { return built_position_; }
  [[nodiscard]] const std::vector<Vec3>& axes_at_build() const { return built_axis_; }

 private:
  bool built_ = false;
  double skin_ = 0;
  std::size_t builds_ = 0;
  std::vector<std::int64_t> built_ids_;     // global IDs at the build (maps history to records)
  std::vector<Vec3> cap_minus_, cap_plus_;  // cap centres at the build
  std::vector<Vec3> built_position_, built_axis_;
  std::vector<double> slot_geometry_;  // the build's records by slot (dem/shaft_reach.hpp)
};

}  // namespace rodbed
