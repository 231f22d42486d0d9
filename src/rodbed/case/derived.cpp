#include "rodbed/case/derived.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/core/spring_dashpot.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {

double ergun_minimum_fluidisation(double eps, double phi, double d_e, double rho_p, double rho_f,
                                  double mu_f, double g) {
  // a U^2 + b U = (1 - eps)(rho_p - rho_f) g, the Ergun gradient equal to the buoyant weight
  const double d = phi * d_e;
  const double e3 = eps * eps * eps;
  const double a = 1.75 * rho_f * (1 - eps) / (e3 * d);
  const double b = 150.0 * mu_f * (1 - eps) * (1 - eps) / (e3 * d * d);
  const double rhs = (1 - eps) * (rho_p - rho_f) * g;
  return (-b + std::sqrt(b * b + 4 * a * rhs)) / (2 * a);
}

CaseInfo compute_case_info(const Case& c) {
  CaseInfo info;
  const double g = c.gravity.norm();
  const double area = c.domain[0] * c.domain[1];
  const double kn = c.contact.stiffness_normal;
  const double en = c.contact.restitution_normal;
  info.shortest_contact_time = std::numeric_limits<double>::infinity();
  double weight = 0, buoyant = 0;
  for (const auto& p : c.particles) {
    const auto shape = Spherocylinder::from_total_length(p.diameter, p.length);
    SpeciesInfo s;
    s.name = p.name;
    s.count = p.count;
    s.volume = shape.volume();
    s.mass = s.volume * p.density;
    s.surface_area = shape.surface_area();
    s.equivalent_diameter = shape.equivalent_diameter();
    s.sphericity = shape.sphericity();
    s.axial_inertia = shape.axial_inertia(p.density);
    s.transverse_inertia = shape.transverse_inertia(p.density);
    s.contact_time_pair = contact_time(0.5 * s.mass, kn, en);
    s.contact_time_wall = contact_time(s.mass, kn, en);
    s.damping_pair = damping_coefficient(0.5 * s.mass, kn, en);
    s.damping_wall = damping_coefficient(s.mass, kn, en);
    info.shortest_contact_time = std::min(info.shortest_contact_time, s.contact_time_pair);
    const double n = static_cast<double>(p.count);
    info.bed_mass += n * s.mass;
    info.solids_volume += n * s.volume;
    weight += n * s.mass * g;
    buoyant += n * s.volume * (p.density - c.gas.density) * g;
    info.species.push_back(s);
  }
  info.pressure_drop_weight = weight / area;
  info.pressure_drop_buoyant = buoyant / area;
  info.recommended_dem_step = info.shortest_contact_time / 20.0;
  info.gas_hydrostatic_head = c.gas.density * g * c.domain[2];
  if (!info.species.empty()) {
    const auto& s = info.species.front();
    info.ergun_voidage = c.packing.reference_height > 0
                             ? 1.0 - info.solids_volume / (area * c.packing.reference_height)
                             : 0.45;
    info.ergun_umf =
        ergun_minimum_fluidisation(info.ergun_voidage, s.sphericity, s.equivalent_diameter,
                                   c.particles[0].density, c.gas.density, c.gas.viscosity, g);
  }
  return info;
}

double smallest_rod_diameter(const Case& c) {
  if (c.particles.empty()) throw InputError(c.source_file, "particles", "no rod species");
  double d = std::numeric_limits<double>::infinity();
  for (const ParticleSpec& p : c.particles) d = std::min(d, p.diameter);
  return d;
}

int dem_steps_per_gas_step(const Case& c) {
  const double ratio = c.time.gas_step / c.time.dem_step;
  const double whole = std::round(ratio);
  if (!std::isfinite(ratio) || whole < 1 || std::abs(ratio - whole) > 1e-6 * ratio)
    throw InputError(c.source_file, "time.gas_step",
                     fmt::format("{:g} s is not a whole multiple of time.dem_step {:g} s",
                                 c.time.gas_step, c.time.dem_step));
  return static_cast<int>(whole);
}

}  // namespace rodbed
