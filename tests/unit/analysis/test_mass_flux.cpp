#include <gtest/gtest.h>

#include "rod_lattice.hpp"
#include "rodbed/analysis/mass_flux.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3, kRho = 1395.0;

FrontViewGrid small_bed_grid() {
  return {12, 120, 0.1, 1.0, 0.014};
}

TEST(MassFlux, UniformlyMovingRodsGiveRhoPhiV) {
  // Ten rods rising at 0.3 m/s in the cell (2, 5): <phi_m> = rho_p N V_p v / V_cell (Eq. 32).
  const FrontViewGrid g = small_bed_grid();
  RodFrame f;
  for (int n = 0; n < 10; ++n) {
    test::add_rod(f, Vec3(g.x_centre(2) + 1e-4 * n, 0.007, g.z_centre(5)), Vec3::UnitX(), kD, kL,
                  Vec3(0.1, 0, 0.3));
  }
  FluxMapAccumulator acc(g, {kRho});
  acc.add(view_of(f));
  acc.add(view_of(f));
  const FluxMaps m = acc.result();
  const double v_p = Spherocylinder::from_total_length(kD, kL).volume();
  const double phi = 10 * v_p / g.cell_volume();
  const std::size_t c = g.index(2, 5);
  EXPECT_EQ(m.frames, 2u);
  EXPECT_NEAR(m.solids_fraction[c], phi, 1e-12);
  EXPECT_NEAR(m.mass_flux_z[c], kRho * phi * 0.3, 1e-9);
  EXPECT_NEAR(m.mass_flux_x[c], kRho * phi * 0.1, 1e-9);
  EXPECT_NEAR(m.velocity_z[c], 0.3, 1e-12);
  EXPECT_EQ(m.rod_samples[c], 20.0);
  EXPECT_EQ(m.mass_flux_z[g.index(3, 5)], 0.0);
}

TEST(MassFlux, TimeAverageOfOpposedFramesCancelsFluxButCountsSolids) {
  const FrontViewGrid g = small_bed_grid();
  RodFrame up, down;
  test::add_rod(up, Vec3(0.05, 0.007, 0.2), Vec3::UnitZ(), kD, kL, Vec3(0, 0, 1.0));
  test::add_rod(down, Vec3(0.05, 0.007, 0.2), Vec3::UnitZ(), kD, kL, Vec3(0, 0, -1.0));
  FluxMapAccumulator acc(g, {kRho});
  acc.add(view_of(up));
  acc.add(view_of(down));
  acc.add(view_of(RodFrame{}));  // an empty frame halves nothing but the mean solids
  const FluxMaps m = acc.result();
  const std::size_t c = g.locate(0.05, 0.2);
  EXPECT_NEAR(m.mass_flux_z[c], 0.0, 1e-15);
  const double v_p = Spherocylinder::from_total_length(kD, kL).volume();
  EXPECT_NEAR(m.solids_fraction[c], 2.0 / 3.0 * v_p / g.cell_volume(), 1e-15);
}

TEST(MassFlux, MissingDensityIsAnInputError) {
  RodFrame f;
  test::add_rod(f, Vec3(0.05, 0.007, 0.2), Vec3::UnitZ(), kD, kL);
  f.shape[0] = 1;
  FluxMapAccumulator acc(small_bed_grid(), {kRho});
  EXPECT_THROW(acc.add(view_of(f)), InputError);
}

}  // namespace
}  // namespace rodbed::analysis
