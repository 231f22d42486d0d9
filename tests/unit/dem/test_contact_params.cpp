// Contact parameters against docs/validation-targets.md 3.2 (small and large rods,
// k_n = 6000 N/m).
#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/spring_dashpot.hpp"
#include "rodbed/dem/contact_params.hpp"

namespace rodbed {
namespace {

TEST(ContactParams, SmallAndLargeRodsMatchTable) {
  struct Row {
    double d, lp, tc_pair, tc_wall, zeta_pair, zeta_wall;
  };
  for (const Row& r : {Row{1.5e-3, 6e-3, 1.09344e-4, 1.54636e-4, 0.104650, 0.147998},
                       Row{3e-3, 12e-3, 3.09272e-4, 4.37377e-4, 0.295996, 0.418601}}) {
    std::vector<RodShape> shapes{RodShape::make("rod", r.d, r.lp, 1395.0)};
    ContactSpec spec;
    spec.flat_wall_damping = "per_end";
    ContactParams cp = make_contact_params(spec, shapes);
    EXPECT_NEAR(cp.between(0, 0).contact_time / r.tc_pair, 1.0, 1e-5);
    EXPECT_NEAR(cp.wall[0].contact_time / r.tc_wall, 1.0, 1e-5);
    EXPECT_NEAR(cp.between(0, 0).zeta_n / r.zeta_pair, 1.0, 1e-5);
    EXPECT_NEAR(cp.wall[0].zeta_n / r.zeta_wall, 1.0, 1e-5);
    EXPECT_NEAR(cp.between(0, 0).k_t, 4341.0, 1.0);               // lever R
    EXPECT_DOUBLE_EQ(cp.wall_flat[0].zeta_n, cp.wall[0].zeta_n);  // per_end
    spec.tangential_lever = "half_length";
    spec.flat_wall_damping = "split";
    cp = make_contact_params(spec, shapes);
    EXPECT_NEAR(cp.between(0, 0).k_t, 975.0, 1.0);
    EXPECT_NEAR(cp.wall_flat[0].zeta_n * std::sqrt(2.0) / cp.wall[0].zeta_n, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(cp.between(0, 0).mu, spec.friction_particle);
    EXPECT_DOUBLE_EQ(cp.wall[0].mu, spec.friction_wall);
  }
}

TEST(ContactParams, MixturesAreSymmetricAndUseTheEffectiveMass) {
  std::vector<RodShape> shapes{RodShape::make("rod", 1.5e-3, 6e-3, 1395.0),
                               RodShape::make("ball", 2e-3, 2e-3, 2500.0)};
  const ContactParams cp = make_contact_params(ContactSpec{}, shapes);
  EXPECT_DOUBLE_EQ(cp.between(0, 1).zeta_n, cp.between(1, 0).zeta_n);
  EXPECT_DOUBLE_EQ(cp.between(0, 1).k_t, cp.between(1, 0).k_t);
  const double m_eff = shapes[0].mass * shapes[1].mass / (shapes[0].mass + shapes[1].mass);
  EXPECT_NEAR(cp.between(0, 1).contact_time,
              contact_time(m_eff, 6000.0, ContactSpec{}.restitution_normal), 1e-15);
}

TEST(ContactParams, UnknownNamesAreRejected) {
  std::vector<RodShape> shapes{RodShape::make("rod", 1.5e-3, 6e-3, 1395.0)};
  ContactSpec spec;
  spec.tangential_lever = "elbow";
  EXPECT_THROW(make_contact_params(spec, shapes), InputError);
}

}  // namespace
}  // namespace rodbed
