#include "rodbed/io/checkpoint_checks.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"

namespace rodbed {

namespace {

void check_finite(const std::string& path, const std::vector<double>& v, const char* dataset) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(path, dataset, fmt::format("entry {} is not finite ({})", i, v[i]));
}

void check_finite(const std::string& path, const std::vector<Vec3>& v, const char* dataset) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].allFinite()) throw InputError(path, dataset, fmt::format("row {} is not finite", i));
}

void check_meta(const std::string& path, const CheckpointMeta& m) {
  if (!std::isfinite(m.time) || m.time < 0)
    throw InputError(path, "/meta/time",
                     fmt::format("the time is {}, expected a finite time >= 0 s", m.time));
  if (m.dem_steps < 0)
    throw InputError(path, "/meta/dem_steps", fmt::format("{} steps, expected >= 0", m.dem_steps));
  if (m.gas_steps < 0)
    throw InputError(path, "/meta/gas_steps", fmt::format("{} steps, expected >= 0", m.gas_steps));
}

void check_shapes(const std::string& path, const std::vector<RodShape>& shapes) {
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const RodShape& r = shapes[s];
    const double values[] = {r.radius, r.shaft_length,  r.density,           r.volume,
                             r.mass,   r.axial_inertia, r.transverse_inertia};
    const bool positive = r.radius > 0 && r.density > 0 && r.volume > 0 && r.mass > 0 &&
                          r.axial_inertia > 0 && r.transverse_inertia > 0 && r.shaft_length >= 0;
    if (!positive || !std::all_of(std::begin(values), std::end(values),
                                  [](double x) { return std::isfinite(x); }))
      throw InputError(path, "/shapes",
                       fmt::format("shape {} ('{}') has a non-finite or non-positive size, "
                                   "density or inertia",
                                   s, r.name));
  }
}

void check_rods(const std::string& path, const ParticleStore& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] < 0)
      throw InputError(path, "/particles/id",
                       fmt::format("row {} has the negative rod ID {}", i, p.id[i]));
  std::vector<std::int64_t> ids = p.id;
  std::sort(ids.begin(), ids.end());
  const auto twice = std::adjacent_find(ids.begin(), ids.end());
  if (twice != ids.end())
    throw InputError(path, "/particles/id",
                     fmt::format("rod ID {} is used by more than one rod", *twice));
  // Every real-valued field of the list but the quaternions, which must be unit ones (below).
  p.visit_fields([&](const char* name, const auto& field, unsigned uses) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    using Value = FieldValue<T>;
    if constexpr (std::is_same_v<typename Value::Scalar, double> && !std::is_same_v<T, Quat>) {
      if ((uses & kCheckpointed) == 0) return;
      for (std::size_t i = 0; i < field.size(); ++i) {
        double scalars[Value::kScalars];
        Value::to_scalars(field[i], scalars);
        for (const double x : scalars)
          if (!std::isfinite(x))
            throw InputError(path, std::string("/particles/") + name,
                             fmt::format("rod {} (row {}) has a non-finite value", p.id[i], i));
      }
    }
  });
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Quat& q = p.orientation[i];
    const double norm = q.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > kUnitQuaternionTolerance)
      throw InputError(path, "/particles/orientation",
                       fmt::format("rod {} (row {}) has a quaternion of norm {}, expected a unit "
                                   "quaternion (|q| - 1 within {:g})",
                                   p.id[i], i, norm, kUnitQuaternionTolerance));
    // The axis is stored next to the orientation it derives from; both must tell one story.
    const Vec3 expected = q * Vec3::UnitY();
    if ((p.axis[i] - expected).norm() > kUnitQuaternionTolerance)
      throw InputError(path, "/particles/axis",
                       fmt::format("rod {} (row {}): the axis is not the orientation's body y "
                                   "axis",
                                   p.id[i], i));
  }
}

void check_contacts(const std::string& path, const ParticleStore& p,
                    const std::vector<ContactRecord>& contacts) {
  std::vector<std::int64_t> ids = p.id;
  std::sort(ids.begin(), ids.end());
  const auto exists = [&](std::int64_t id) {
    return std::binary_search(ids.begin(), ids.end(), id);
  };
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactRecord& r = contacts[k];
    if (!exists(r.id_i))
      throw InputError(
          path, "/contacts/id_i",
          fmt::format("contact {} names rod {}, which is not in the checkpoint", k, r.id_i));
    if (r.id_j >= 0) {
      if (!exists(r.id_j))
        throw InputError(
            path, "/contacts/id_j",
            fmt::format("contact {} names rod {}, which is not in the checkpoint", k, r.id_j));
      if (r.id_j == r.id_i)
        throw InputError(path, "/contacts/id_j",
                         fmt::format("contact {} is between rod {} and itself", k, r.id_i));
    } else if (r.id_j != -1) {
      throw InputError(
          path, "/contacts/id_j",
          fmt::format("contact {} has id_j {}, expected a rod ID or -1 (a wall)", k, r.id_j));
    } else if (r.wall < 0 || (r.end != 0 && r.end != 1)) {
      throw InputError(path, "/contacts/wall",
                       fmt::format("wall contact {} has wall {} and end {}, expected a wall "
                                   "index >= 0 and end 0 or 1",
                                   k, r.wall, r.end));
    }
    if (!r.tangential_displacement.allFinite())
      throw InputError(path, "/contacts/tangential_displacement",
                       fmt::format("contact {} is not finite", k));
  }
}

void check_neighbours(const std::string& path, const NeighbourReference& ref, std::size_t rods) {
  check_finite(path, ref.position, "/neighbours/position");
  check_finite(path, ref.axis, "/neighbours/axis");
  const auto& ch = ref.force_chunks;
  if (ref.ranks > 1) {
    // One split per process, each rising from 0 over that process's rods and ghosts.
    const auto ranks = static_cast<std::size_t>(ref.ranks);
    bool ordered = ch.empty() || (ch.size() % ranks == 0 && ch.size() / ranks >= 2);
    const std::size_t per = ordered && !ch.empty() ? ch.size() / ranks : 0;
    for (std::size_t k = 0; ordered && k < ch.size(); ++k)
      ordered = k % per == 0 ? ch[k] == 0 : ch[k - 1] <= ch[k];
    if (!ordered)
      throw InputError(path, "/neighbours/force_chunks",
                       fmt::format("expected {} splits of slot bounds, each rising from 0", ranks));
    return;
  }
  bool ordered = ch.empty() || (ch.size() >= 2 && ch.front() == 0 &&
                                ch.back() == static_cast<std::int64_t>(rods));
  for (std::size_t t = 1; ordered && t < ch.size(); ++t) ordered = ch[t - 1] <= ch[t];
  if (!ordered)
    throw InputError(path, "/neighbours/force_chunks",
                     fmt::format("expected slot bounds rising from 0 to the {} rods", rods));
}

void check_gas(const std::string& path, const GasFields& g) {
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(g.grid.length[d]) || !(g.grid.length[d] > 0))
      throw InputError(path, "/gas/length", "the gas grid's size is not finite and positive");
  check_finite(path, g.u, "/gas/u");
  check_finite(path, g.v, "/gas/v");
  check_finite(path, g.w, "/gas/w");
  check_finite(path, g.pressure, "/gas/pressure");
  check_finite(path, g.solids_velocity, "/gas/solids_velocity");
  check_finite(path, g.explicit_source, "/gas/explicit_source");
  // 0 < eps <= 1 as the gas step requires (round-off above 1 allowed, as there).
  const auto check_voidage = [&](const std::vector<double>& eps, const char* dataset) {
    for (std::size_t c = 0; c < eps.size(); ++c)
      if (!(eps[c] > 0 && eps[c] <= 1 + 1e-12))
        throw InputError(
            path, dataset,
            fmt::format("cell {} has void fraction {}, expected 0 < eps <= 1", c, eps[c]));
  };
  check_voidage(g.voidage, "/gas/voidage");
  check_voidage(g.voidage_old, "/gas/voidage_old");
  for (std::size_t c = 0; c < g.exchange_coefficient.size(); ++c)
    if (!std::isfinite(g.exchange_coefficient[c]) || g.exchange_coefficient[c] < 0)
      throw InputError(
          path, "/gas/exchange_coefficient",
          fmt::format("cell {} has {}, expected a finite K >= 0", c, g.exchange_coefficient[c]));
}

}  // namespace

void check_checkpoint_contents(const std::string& path, const Checkpoint& c) {
  check_meta(path, c.meta);
  check_shapes(path, c.particles.shapes);
  check_rods(path, c.particles);
  check_contacts(path, c.particles, c.contacts);
  check_neighbours(path, c.neighbours, c.particles.size());
  if (c.gas) check_gas(path, *c.gas);
}

}  // namespace rodbed
