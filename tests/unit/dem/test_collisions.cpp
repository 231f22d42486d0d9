// Binary collisions against the linear spring-dashpot solution (docs/model.md section 3.3,
// docs/validation-targets.md 3.2): restitution within 1 % and contact duration within 2 % at the
// case's DEM step (5e-6 s = t_c/22 for a small-rod pair), for e_n = 0.43 and 0.9, rod-rod
// (broadside, end-on, crossing), rod-sphere, and rod-wall (end-on, flat with both damping rules).
// Plus energy conservation for e_n = 1 and its second-order convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dem_test_support.hpp"
#include "rodbed/core/spring_dashpot.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {
namespace {

struct Outcome {
  double restitution = 0;  // normal rebound / approach speed
  double duration = 0;     // s, from the interpolated zero crossings of the gap
};

// Runs until the bodies have separated; `gap` is the surface distance, `normal_speed` the
// approach speed along the fixed collision normal (positive when approaching).
Outcome collide(DemSystem& dem, double dt, const std::function<double(const DemSystem&)>& gap,
                const std::function<double(const DemSystem&)>& normal_speed) {
  const double v0 = normal_speed(dem);
  double t_in = -1, t_out = -1;
  double g_prev = gap(dem), t_prev = dem.time();
  for (int s = 0; s < 200000 && t_out < 0; ++s) {
    dem.step(dt);
    const double g = gap(dem);
    if (t_in < 0 && g_prev > 0 && g <= 0) t_in = t_prev + dt * g_prev / (g_prev - g);
    if (t_in >= 0 && g_prev <= 0 && g > 0) t_out = t_prev + dt * (-g_prev) / (g - g_prev);
    g_prev = g;
    t_prev = dem.time();
  }
  EXPECT_GT(t_out, 0) << "no separation";
  for (int s = 0; s < 5; ++s) dem.step(dt);  // the dashpot acts up to half a step after
  return {-normal_speed(dem) / v0, t_out - t_in};
}

double pair_gap(const DemSystem& d) {
  const auto& p = d.particles();
  const auto& si = p.shapes[p.shape[0]];
  const auto& sj = p.shapes[p.shape[1]];
  return closest_points(p.position[0], p.axis[0], si.half_shaft(), p.position[1], p.axis[1],
                        sj.half_shaft())
             .distance -
         si.radius - sj.radius;
}

struct PairSetup {
  const char* name;
  Vec3 axis_i, axis_j, offset_j;  // offset along the normal direction n
  Vec3 normal;
  bool sphere_j = false;
};

class Collisions : public ::testing::TestWithParam<double> {};

TEST_P(Collisions, RodRodAndRodSphere) {
  const double e = GetParam();
  const double dt = 5e-6, speed = 0.5;
  const PairSetup setups[] = {
      {"broadside", Vec3::UnitY(), Vec3::UnitY(), Vec3(1.5e-3, 0, 0), Vec3::UnitX()},
      {"end-on", Vec3::UnitX(), Vec3::UnitX(), Vec3(6.0e-3, 0, 0), Vec3::UnitX()},
      {"crossing", Vec3::UnitX(), Vec3::UnitY(), Vec3(0, 0, 1.5e-3), Vec3::UnitZ()},
      {"rod-sphere", Vec3::UnitY(), Vec3::UnitZ(), Vec3(1.75e-3, 0, 0), Vec3::UnitX(), true},
  };
  for (const auto& s : setups) {
    Case c = test::empty_case();
    c.contact.restitution_normal = e;
    ParticleSpec ball = test::small_rod();
    ball.name = "ball";
    ball.diameter = ball.length = 2.0e-3;
    c.particles.push_back(ball);
    DemSystem dem(c);
    auto& ps = dem.particles();
    const Vec3 start = s.offset_j + 0.3e-3 * s.normal;
    ps.add(0, 0, Vec3::Zero(), test::along(s.axis_i), 0.5 * speed * s.normal);
    ps.add(1, s.sphere_j ? 1 : 0, start, test::along(s.axis_j), -0.5 * speed * s.normal);
    const Vec3 n = s.normal;
    const Outcome o = collide(dem, dt, pair_gap, [n](const DemSystem& d) {
      return (d.particles().velocity[0] - d.particles().velocity[1]).dot(n);
    });
    const double m_eff = effective_mass(ps.shapes[ps.shape[0]].mass, ps.shapes[ps.shape[1]].mass);
    EXPECT_NEAR(o.restitution / e, 1.0, 0.01) << s.name;
    EXPECT_NEAR(o.duration / contact_time(m_eff, 6000.0, e), 1.0, 0.02) << s.name;
    // Head-on through both centres: no rotation may be induced.
    EXPECT_LT(ps.omega[0].norm() + ps.omega[1].norm(), 1e-9) << s.name;
  }
}

TEST_P(Collisions, RodOnWall) {
  const double e = GetParam();
  const double dt = 5e-6, speed = 0.5;
  struct WallSetup {
    const char* name;
    Vec3 axis;
    std::string damping;
    double expected_e, duration_factor;  // duration in units of t_c(m)
  };
  // A flat rod: two springs in parallel on one mass. "split" gives each end the dashpot of
  // M = m/2 (rebound e_n, duration t_c/sqrt 2); "per_end" uses M = m per end, so the damping
  // ratio grows by sqrt 2 (e = 0.290 and 0.734 t_c for e_n = 0.43,
  // docs/validation-targets.md 3.2).
  const double ln_e = std::log(e);
  const double xi = -ln_e / std::sqrt(kPi * kPi + ln_e * ln_e);
  const double xi2 = std::sqrt(2.0) * xi;  // damping ratio with per_end
  const double e_per_end = std::exp(-kPi * xi2 / std::sqrt(1 - xi2 * xi2));
  const double tc_per_end = kPi / (std::sqrt(2.0) * std::sqrt(1 - xi2 * xi2)) /
                            (kPi / std::sqrt(1 - xi * xi));  // ratio to t_c(m), same k/m
  const WallSetup setups[] = {
      {"end-on", Vec3::UnitZ(), "split", e, 1.0},
      {"flat split", Vec3::UnitX(), "split", e, 1.0 / std::sqrt(2.0)},
      {"flat per_end", Vec3::UnitX(), "per_end", e_per_end, tc_per_end},
  };
  if (e == 0.43) {
    EXPECT_NEAR(e_per_end, 0.290, 0.0005);
    EXPECT_NEAR(tc_per_end, 0.734, 0.0005);
  }
  for (const auto& s : setups) {
    Case c = test::empty_case();
    c.contact.restitution_normal = e;
    c.contact.flat_wall_damping = s.damping;
    c.walls.planes = {PlaneSpec{Vec3::Zero(), Vec3::UnitZ()}};
    DemSystem dem(c);
    auto& ps = dem.particles();
    const double reach = 0.75e-3 + 2.25e-3 * std::abs(s.axis.z());
    ps.add(0, 0, Vec3(0, 0, reach + 0.3e-3), test::along(s.axis), Vec3(0, 0, -speed));
    auto gap = [](const DemSystem& d) {
      const auto& p = d.particles();
      const auto& sh = p.shapes[0];
      return p.position[0].z() - sh.half_shaft() * std::abs(p.axis[0].z()) - sh.radius;
    };
    const Outcome o =
        collide(dem, dt, gap, [](const DemSystem& d) { return -d.particles().velocity[0].z(); });
    const double m = ps.shapes[0].mass;
    EXPECT_NEAR(o.restitution / s.expected_e, 1.0, 0.01) << s.name;
    EXPECT_NEAR(o.duration / (s.duration_factor * contact_time(m, 6000.0, e)), 1.0, 0.02) << s.name;
    EXPECT_LT(ps.omega[0].norm(), 1e-9) << s.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Restitution, Collisions, ::testing::Values(0.43, 0.9));

// e_n = 1, no friction: an off-centre rod-rod impact (translation and rotation) conserves the
// kinetic energy to 1e-4 at the case step, and the error falls at least ~4x when the step halves.
double energy_error(double dt) {
  Case c = test::empty_case();
  c.contact.restitution_normal = 1.0;
  c.contact.friction_particle = 0;
  c.contact.rolling_friction_particle = 0;
  DemSystem dem(c);
  auto& ps = dem.particles();
  ps.add(0, 0, Vec3::Zero(), test::along(Vec3::UnitX()), Vec3(0, 0, 0.25));
  ps.add(1, 0, Vec3(1.7e-3, 0.6e-3, 1.9e-3), test::along(Vec3(0.3, 1, 0.2).normalized()),
         Vec3(0, 0, -0.25));
  const double e0 = dem.stats().kinetic_translational + dem.stats().kinetic_rotational;
  bool touched = false;
  for (int s = 0; s < int(2e-3 / dt); ++s) {
    dem.step(dt);
    touched = touched || dem.stats().contacts_particle > 0;
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(dem.stats().contacts_particle, 0u);
  const DemStats st = dem.stats();
  EXPECT_GT(st.kinetic_rotational, 1e-3 * e0);  // the impact did spin the rods
  return std::abs(st.kinetic_translational + st.kinetic_rotational - e0) / e0;
}

TEST(Collisions, ElasticImpactConservesEnergyAtSecondOrder) {
  const double err1 = energy_error(5e-6);
  const double err2 = energy_error(2.5e-6);
  EXPECT_LT(err1, 1e-4);
  // At least second order. (The switch-on of the spring is integrated exactly over the kick
  // window, which removes the leading phase-dependent error: the ratio is often well above 4.)
  EXPECT_GT(err1 / err2, 3.5);
}

}  // namespace
}  // namespace rodbed
