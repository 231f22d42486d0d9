// The four-rods-at-once first half step (kick_drift.hpp) against the scalar one rod by rod: two
// shapes interleaved, rods at rest, slow and fast spinners (the fast ones turn too far in a
// step for the Taylor sine and take the scalar path), forces and torques of contact size, and
// rods that have moved beyond the skin; a rod count that is not a multiple of four.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/kick_drift.hpp"

namespace rodbed {
namespace {

struct Rods {
  std::vector<Vec3> position, axis, velocity, omega, force, torque, v_half, l_half, cap_minus,
      cap_plus;
  std::vector<Quat> orientation;
  std::vector<std::int32_t> shape;
  std::vector<std::uint32_t> slot;
  std::vector<BodyGeometry> geom;
  std::vector<BodyMotion> motion;
  std::vector<std::int32_t> slot_shape;
  std::vector<ShapeConstants> shapes;

  KickDrift view(double dt, double skin) {
    KickDrift k;
    k.position = position.data();
    k.orientation = orientation.data();
    k.axis = axis.data();
    k.velocity = velocity.data();
    k.omega = omega.data();
    k.force = force.data();
    k.torque = torque.data();
    k.shape = shape.data();
    k.shapes = shapes.data();
    k.v_half = v_half.data();
    k.l_half = l_half.data();
    k.geom = geom.data();
    k.motion = motion.data();
    k.slot_shape = slot_shape.data();
    k.slot = slot.data();
    k.cap_minus = cap_minus.data();
    k.cap_plus = cap_plus.data();
    k.skin_limit2 = 0.25 * skin * skin;
    k.dt = dt;
    return k;
  }
};

ShapeConstants shape_constants(double diameter, double length, double density) {
  const double r = 0.5 * diameter, h = 0.5 * (length - diameter);
  const double pi = std::acos(-1.0);
  const double m = density * pi * r * r * (2 * h + 4.0 / 3.0 * r);
  // Inertia of a solid cylinder of the full length: enough for a kernel comparison.
  const double it = m * (3 * r * r + length * length) / 12, ia = 0.5 * m * r * r;
  return {1 / m, it, ia, 1 / it, 1 / ia, h, r, h + r};
}

Rods make_rods(std::size_t n, double skin) {
  Rods rods;
  rods.shapes = {shape_constants(1.5e-3, 6e-3, 1000), shape_constants(3e-3, 12e-3, 1200)};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> g(-1.0, 1.0), u01(0.0, 1.0);
  const auto unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u01(rng)); };
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::int32_t>(i % 3 == 0 ? 1 : 0);
    const ShapeConstants& k = rods.shapes[static_cast<std::size_t>(s)];
    const Quat q(Eigen::AngleAxisd(std::acos(-1.0) * g(rng), unit()));
    rods.shape.push_back(s);
    rods.orientation.push_back(q);
    rods.axis.push_back(q * Vec3::UnitY());
    rods.position.emplace_back(0.1 * u01(rng), 0.014 * u01(rng), 0.2 * u01(rng));
    const bool at_rest = i % 11 == 0;
    rods.velocity.push_back(at_rest ? Vec3(Vec3::Zero()) : Vec3(log_uniform(1e-4, 3.0) * unit()));
    // Up to 3e4 rad/s: 0.5 |w| dt reaches beyond the Taylor range (0.03) for the fastest.
    rods.omega.push_back(at_rest ? Vec3(Vec3::Zero()) : Vec3(log_uniform(1e-2, 3e4) * unit()));
    rods.force.push_back(at_rest ? Vec3(Vec3::Zero()) : Vec3(log_uniform(1e-6, 1.0) * unit()));
    rods.torque.push_back(at_rest ? Vec3(Vec3::Zero()) : Vec3(log_uniform(1e-9, 1e-3) * unit()));
    // Caps at the build: most within the skin, some beyond it.
    const double moved = i % 13 == 0 ? 0.6 * skin : 0.1 * skin;
    const Vec3 minus = rods.position.back() - k.half_shaft * rods.axis.back() + moved * unit();
    const Vec3 plus = rods.position.back() + k.half_shaft * rods.axis.back();
    rods.cap_minus.push_back(minus);
    rods.cap_plus.push_back(plus);
  }
  rods.v_half.assign(n, Vec3::Zero());
  rods.l_half.assign(n, Vec3::Zero());
  rods.geom.resize(n);
  rods.motion.resize(n);
  rods.slot_shape.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) rods.slot.push_back(static_cast<std::uint32_t>(n - 1 - i));
  return rods;
}

void expect_near(const Vec3& a, const Vec3& b, double tol, const char* what, std::size_t i) {
  EXPECT_LE((a - b).norm(), tol) << what << " of rod " << i;
}

TEST(KickDrift, FourAtOnceAgreesWithTheScalarStep) {
  const double dt = 5e-6, skin = 0.3e-3;
  const std::size_t n = 4003;
  const Rods input = make_rods(n, skin);
  Rods four = input, ref = input;
  const KickDriftResult r4 = kick_drift(four.view(dt, skin), 0, n);
  const KickDriftResult rr = kick_drift_scalar(ref.view(dt, skin), 0, n);
  // Round-off of fused multiply-adds in another order: a few ulps of each quantity's scale.
  std::size_t fast_turns = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v_scale = std::max(1.0, ref.velocity[i].norm());
    const double w_scale = std::max(1.0, ref.omega[i].norm());
    expect_near(four.position[i], ref.position[i], 1e-15, "position", i);
    expect_near(four.axis[i], ref.axis[i], 1e-14, "axis", i);
    EXPECT_LE((four.orientation[i].coeffs() - ref.orientation[i].coeffs()).norm(), 1e-14) << i;
    expect_near(four.velocity[i], ref.velocity[i], 1e-14 * v_scale, "velocity", i);
    expect_near(four.v_half[i], ref.v_half[i], 1e-14 * v_scale, "half-step velocity", i);
    expect_near(four.omega[i], ref.omega[i], 1e-12 * w_scale, "omega", i);
    const double l_scale = std::max(1e-12, ref.l_half[i].norm());
    expect_near(four.l_half[i], ref.l_half[i], 1e-13 * l_scale, "angular momentum", i);
    const BodyGeometry &g4 = four.geom[i], &gr = ref.geom[i];
    expect_near(g4.position, gr.position, 1e-15, "copied position", i);
    expect_near(g4.axis, gr.axis, 1e-14, "copied axis", i);
    EXPECT_EQ(g4.half_shaft, gr.half_shaft);
    EXPECT_EQ(g4.radius, gr.radius);
    const BodyMotion &m4 = four.motion[i], &mr = ref.motion[i];
    // motion[i] is the copy of the rod in slot i (rod n - 1 - i): its own scales.
    const double mv_scale = std::max(1.0, mr.velocity.norm());
    const double mw_scale = std::max(1.0, mr.omega.norm());
    expect_near(m4.velocity, mr.velocity, 1e-14 * mv_scale, "copied velocity", i);
    expect_near(m4.omega, mr.omega, 1e-12 * mw_scale, "copied omega", i);
    EXPECT_EQ(m4.inv_transverse, mr.inv_transverse);
    EXPECT_EQ(m4.inv_axial, mr.inv_axial);
    EXPECT_EQ(four.slot_shape[i], ref.slot_shape[i]);
    EXPECT_EQ(four.slot_shape[i], input.shape[n - 1 - i]);
    fast_turns += input.omega[i].norm() * dt > 0.06 ? 1 : 0;  // 0.5 |w| dt beyond 0.03
  }
  EXPECT_GT(fast_turns, 10u);  // the scalar fallback is exercised
  EXPECT_NEAR(r4.v2, rr.v2, 1e-14 * rr.v2);
  EXPECT_NEAR(r4.w2, rr.w2, 1e-12 * rr.w2);
  EXPECT_EQ(r4.moved, rr.moved);
  EXPECT_TRUE(rr.moved);
}

TEST(KickDrift, SecondHalfKickFourAtOnceAgreesWithTheScalarOne) {
  const double dt = 5e-6, skin = 0.3e-3;
  const std::size_t n = 1023;
  Rods rods = make_rods(n, skin);
  kick_drift_scalar(rods.view(dt, skin), 0, n);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> g(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {  // the step's new forces
    rods.force[i] = 1e-3 * Vec3(g(rng), g(rng), g(rng));
    rods.torque[i] = 1e-6 * Vec3(g(rng), g(rng), g(rng));
  }
  Rods four = rods, ref = rods;
  second_half_kick(four.view(dt, skin), 0, n);
  second_half_kick_scalar(ref.view(dt, skin), 0, n);
  for (std::size_t i = 0; i < n; ++i) {
    expect_near(four.velocity[i], ref.velocity[i], 1e-14 * std::max(1.0, ref.velocity[i].norm()),
                "velocity", i);
    expect_near(four.omega[i], ref.omega[i], 1e-12 * std::max(1.0, ref.omega[i].norm()), "omega",
                i);
    // and the kick did something: the new force changed the velocity
    EXPECT_GT((four.velocity[i] - rods.v_half[i]).norm(), 0.0);
  }
}

TEST(KickDrift, NoRodBeyondTheSkinReportsNoMove) {
  const double dt = 5e-6, skin = 0.3e-3;
  const std::size_t n = 64;
  Rods rods = make_rods(n, skin);
  for (std::size_t i = 0; i < n; ++i) {
    const ShapeConstants& k = rods.shapes[static_cast<std::size_t>(rods.shape[i])];
    rods.cap_minus[i] = rods.position[i] - k.half_shaft * rods.axis[i];
    rods.cap_plus[i] = rods.position[i] + k.half_shaft * rods.axis[i];
    rods.velocity[i] = Vec3(0.01, 0, 0);  // 5e-8 m in the step, far below the skin
    rods.omega[i] = Vec3(0, 0, 1);
  }
  EXPECT_FALSE(kick_drift(rods.view(dt, skin), 0, n).moved);
  rods = make_rods(n, skin);
  rods.cap_minus[37] += Vec3(0.6 * skin, 0, 0);  // one rod in the four-at-once part
  for (std::size_t i = 0; i < n; ++i) {
    const ShapeConstants& k = rods.shapes[static_cast<std::size_t>(rods.shape[i])];
    if (i != 37) rods.cap_minus[i] = rods.position[i] - k.half_shaft * rods.axis[i];
    rods.cap_plus[i] = rods.position[i] + k.half_shaft * rods.axis[i];
    rods.velocity[i] = Vec3(0.01, 0, 0);
    rods.omega[i] = Vec3(0, 0, 1);
  }
  EXPECT_TRUE(kick_drift(rods.view(dt, skin), 0, n).moved);
}

}  // namespace
}  // namespace rodbed
