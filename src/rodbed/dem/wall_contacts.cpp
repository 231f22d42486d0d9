#include "rodbed/dem/wall_contacts.hpp"

#include <algorithm>

#include "rodbed/dem/contact_frame.hpp"
#include "rodbed/dem/contact_law.hpp"

namespace rodbed {

template <bool UpdateHistory>
void wall_contact_forces(const WallBatch& in, std::size_t first, std::size_t end, Vec3* force,
                         Vec3* torque, WallTally& sums) {
  WallTally tally;              // local: no store through `sums` per contact
  const ContactBody wall_body;  // static, infinitely heavy
  for (std::size_t a = first; a < end; ++a) {
    const BodyGeometry& g = in.geom[a];
    const BodyMotion& m = in.motion[a];
    const std::int32_t shape = in.shape[a];
    ContactBody body;
    body.axis = g.axis;
    body.inv_inertia_transverse = m.inv_transverse;
    body.inv_inertia_axial = m.inv_axial;
    Vec3 fa = Vec3::Zero(), ta = Vec3::Zero();  // accumulated locally, stored once
    const double h = g.half_shaft;
    const Vec3 caps[2] = {g.position - h * g.axis, g.position + h * g.axis};
    const int n_caps = (h > 0) ? 2 : 1;  // a sphere has one centre
    for (std::uint32_t k = in.wall_begin[a]; k < in.wall_begin[a + 1]; ++k) {
      const Wall& w = in.walls[in.wall[k]];
      double ov[2];
      for (int e = 0; e < 2; ++e) ov[e] = wall_overlap(caps[e], g.radius, w);
      // Both caps on (or near) one wall act in parallel on one mass: their own dashpots
      // (ContactParams::wall_flat).
      const bool flat = n_caps == 2 && ov[0] > -in.near && ov[1] > -in.near;
      const PairParams& p = flat ? in.params_flat[shape] : in.params[shape];
      for (int e = 0; e < n_caps; ++e) {
        const std::size_t c = 2 * std::size_t{k} + static_cast<std::size_t>(e);
        if (ov[e] <= 0) {
          if constexpr (UpdateHistory) {
            if (in.touching[c] != 0) {
              in.history[c].setZero();
              in.touching[c] = 0;
            }
          }
          if (ov[e] > -in.near) {
            const ContactFrame frame = rod_wall_frame(g, m, caps[e], w);
            const Vec3 f = near_contact_force(p, in.clip_normal, frame, in.dt);
            fa += f;
            ta += frame.lever_i.cross(f);
          }
          continue;
        }
        const ContactFrame frame = rod_wall_frame(g, m, caps[e], w);
        const ContactOutput out = contact_force<UpdateHistory>(p, in.clip_normal, frame, body,
                                                               wall_body, in.history[c], in.dt);
        if constexpr (UpdateHistory) in.touching[c] = 1;
        fa += out.force_i;
        ta += frame.lever_i.cross(out.force_i) + out.rolling_i;
        ++tally.contacts;
        tally.max_overlap = std::max(tally.max_overlap, ov[e]);
        tally.max_overlap_fraction =
            std::max(tally.max_overlap_fraction, ov[e] * inverse_diameter(g));
      }
    }
    force[a] += fa;
    torque[a] += ta;
    tally.force += fa;
  }
  sums.contacts += tally.contacts;
  sums.max_overlap = std::max(sums.max_overlap, tally.max_overlap);
  sums.max_overlap_fraction = std::max(sums.max_overlap_fraction, tally.max_overlap_fraction);
  sums.force += tally.force;
}

template void wall_contact_forces<true>(const WallBatch&, std::size_t, std::size_t, Vec3*, Vec3*,
                                        WallTally&);
template void wall_contact_forces<false>(const WallBatch&, std::size_t, std::size_t, Vec3*, Vec3*,
                                         WallTally&);

}  // namespace rodbed
