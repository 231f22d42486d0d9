#include "rodbed/dem/contact_params.hpp"

#include <cmath>

#include "rodbed/core/spring_dashpot.hpp"

namespace rodbed {

namespace {

double mean_inertia(const RodShape& s) {
  return (2.0 * s.transverse_inertia + s.axial_inertia) / 3.0;  // <I>, Table 3 row 6
}

// Normal and tangential oscillators tuned to the same contact time (docs/model.md 3.3).
PairParams build(const ContactSpec& spec, double m_eff, double m_t, double mu, double mu_roll) {
  PairParams p;
  p.k_n = spec.stiffness_normal;
  p.zeta_n = damping_coefficient(m_eff, p.k_n, spec.restitution_normal);
  p.contact_time = contact_time(m_eff, p.k_n, spec.restitution_normal);
  p.k_t = stiffness_for_contact_time(m_t, p.contact_time, spec.restitution_tangential);
  p.zeta_t = damping_coefficient(m_t, p.k_t, spec.restitution_tangential);
  p.mu = mu;
  p.mu_roll = mu_roll;
  p.omega2_n = p.k_n / m_eff;
  p.omega2_t = p.k_t / m_t;
  return p;
}

}  // namespace

double tangential_lever(const RodShape& s, TangentialLever lever) {
  return lever == TangentialLever::radius ? s.radius : 0.5 * s.total_length();
}

double tangential_effective_mass(const RodShape& i, const RodShape* j, TangentialLever lever) {
  const double li = tangential_lever(i, lever);
  double inv = 1.0 / i.mass + li * li / mean_inertia(i);
  if (j != nullptr) {
    const double lj = tangential_lever(*j, lever);
    inv += 1.0 / j->mass + lj * lj / mean_inertia(*j);
  }
  return 1.0 / inv;
}

ContactParams make_contact_params(const ContactSpec& spec, const std::vector<RodShape>& shapes) {
  // One contact law so far: the lookup only refuses a name the registry does not hold.
  (void)find_model(contact_models(), spec.model, "contact.model");
  const TangentialLever lever =
      find_model(tangential_levers(), spec.tangential_lever, "contact.tangential_lever");
  const bool split = find_model(flat_wall_dampings(), spec.flat_wall_damping,
                                "contact.flat_wall_damping") == FlatWallDamping::split;

  ContactParams cp;
  cp.n_shapes = shapes.size();
  cp.clip_normal_force = spec.clip_normal_force;
  cp.pair.resize(cp.n_shapes * cp.n_shapes);
  for (std::size_t a = 0; a < cp.n_shapes; ++a) {
    for (std::size_t b = 0; b < cp.n_shapes; ++b) {
      const double m_eff = effective_mass(shapes[a].mass, shapes[b].mass);
      const double m_t = tangential_effective_mass(shapes[a], &shapes[b], lever);
      cp.pair[a * cp.n_shapes + b] =
          build(spec, m_eff, m_t, spec.friction_particle, spec.rolling_friction_particle);
    }
    const double m = shapes[a].mass;
    const double m_t = tangential_effective_mass(shapes[a], nullptr, lever);
    cp.wall.push_back(build(spec, m, m_t, spec.friction_wall, spec.rolling_friction_wall));
    // Both caps on one wall act in parallel on one mass; "split" gives each half of it so a
    // flat drop rebounds with e_n (docs/model.md section 3.3, flat rod on a wall). The
    // springs keep k_n and k_t; only the dashpots change (zeta ~ sqrt(M k)).
    PairParams flat = cp.wall.back();
    if (split) {
      flat.zeta_n = damping_coefficient(0.5 * m, flat.k_n, spec.restitution_normal);
      flat.zeta_t = damping_coefficient(0.5 * m_t, flat.k_t, spec.restitution_tangential);
    }
    // Two springs in parallel on one mass: twice the squared frequency.
    flat.omega2_n = 2.0 * cp.wall.back().omega2_n;
    flat.omega2_t = 2.0 * cp.wall.back().omega2_t;
    cp.wall_flat.push_back(flat);
  }
  return cp;
}

}  // namespace rodbed
