// Interpolation of the gas fields to points (what the coupling reads at each rod): linear
// fields are reproduced exactly where the stencil is interior; no-slip walls bring the
// tangential velocity to zero at the wall plane.
#include <gtest/gtest.h>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

GasSettings box(WallCondition wall) {
  GasSettings s;
  s.cells = {5, 4, 6};
  s.domain = Vec3(0.05, 0.02, 0.06);
  s.wall_condition = wall;
  s.gravity_on = false;
  return s;
}

// a linear field a + B x per component
Vec3 linear_velocity(const Vec3& x) {
  return Vec3(0.3 + 2.0 * x[0] - 1.0 * x[1] + 0.5 * x[2], -0.2 + 0.7 * x[0] + 3.0 * x[1] - x[2],
              1.5 - 4.0 * x[0] + 0.2 * x[1] + 6.0 * x[2]);
}

void fill_linear(GasSolver& solver) {
  GasFields& f = solver.fields();
  const Vec3 h = f.grid.spacing();
  const auto n = f.grid.n;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        f.u[f.u_index(i, j, k)] =
            linear_velocity(Vec3(i * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]))[0];
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        f.v[f.v_index(i, j, k)] =
            linear_velocity(Vec3((i + 0.5) * h[0], j * h[1], (k + 0.5) * h[2]))[1];
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        f.w[f.w_index(i, j, k)] =
            linear_velocity(Vec3((i + 0.5) * h[0], (j + 0.5) * h[1], k * h[2]))[2];
}

TEST(GasProbes, VelocityIsTrilinearInTheInterior) {
  GasSolver solver(box(WallCondition::free_slip));
  fill_linear(solver);
  const Vec3 h = solver.fields().grid.spacing();
  // points at least half a cell from every boundary
  for (const Vec3& x : {Vec3(0.013, 0.0071, 0.0222), Vec3(0.031, 0.0129, 0.047),
                        Vec3(0.5 * h[0] + 1e-6, 0.5 * h[1] + 1e-6, 0.5 * h[2] + 1e-6)}) {
    const Vec3 got = solver.velocity_at(x);
    const Vec3 want = linear_velocity(x);
    EXPECT_NEAR((got - want).norm(), 0.0, 1e-12) << x.transpose();
  }
}

TEST(GasProbes, NoSlipWallsBringTheTangentialVelocityToZero) {
  GasSolver solver(box(WallCondition::no_slip));
  fill_linear(solver);
  const Vec3 h = solver.fields().grid.spacing();
  // on the wall y = 0 the x and z components vanish; half a cell in, they are the centre values
  const Vec3 on_wall(0.021, 0.0, 0.033);
  EXPECT_NEAR(solver.velocity_at(on_wall)[0], 0.0, 1e-14);
  EXPECT_NEAR(solver.velocity_at(on_wall)[2], 0.0, 1e-14);
  const Vec3 half_in(0.021, 0.5 * h[1], 0.033);
  EXPECT_NEAR(solver.velocity_at(half_in)[0], linear_velocity(half_in)[0], 1e-12);
  // a quarter cell in: half of the first centre value (linear from the wall)
  const Vec3 quarter_in(0.021, 0.25 * h[1], 0.033);
  EXPECT_NEAR(solver.velocity_at(quarter_in)[2], 0.5 * linear_velocity(half_in)[2], 1e-12);
  // free slip: constant between the first centre and the wall
  GasSolver slip(box(WallCondition::free_slip));
  fill_linear(slip);
  EXPECT_NEAR(slip.velocity_at(on_wall)[0], linear_velocity(half_in)[0], 1e-12);
}

TEST(GasProbes, PressureGradientAndVoidFractionOfLinearFields) {
  GasSettings s = box(WallCondition::no_slip);
  s.outlet_pressure = 50.0;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const auto n = f.grid.n;
  const Vec3 top(0, 0, s.domain[2]);
  const auto fill = [&](const Vec3& grad) {
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec3 x = f.grid.cell_centre(i, j, k);
          // the bottom row's pressure sits at the inlet plane
          const Vec3 at(x[0], x[1], solver.pressure_height(k));
          f.pressure[f.grid.index(i, j, k)] = s.outlet_pressure + grad.dot(at - top);
          f.voidage[f.grid.index(i, j, k)] = 0.4 + 2.0 * x[0] + 5.0 * x[2];
        }
  };
  // A general linear pressure: exact below the centres of the second-highest cells (the top
  // cells also see the uniform outlet pressure, which a lateral gradient contradicts).
  const Vec3 grad(120.0, -40.0, -900.0);
  fill(grad);
  const double z_top = f.grid.cell_centre(0, 0, n[2] - 2)[2];
  for (const Vec3& x :
       {Vec3(0.001, 0.0005, 0.001), Vec3(0.024, 0.011, 0.03), Vec3(0.049, 0.0199, z_top - 1e-6)}) {
    EXPECT_NEAR((solver.pressure_gradient_at(x) - grad).norm(), 0.0, 1e-9) << x.transpose();
  }
  // A vertical one, p = p_out at the outlet plane: exact up to the outlet.
  const Vec3 vertical(0.0, 0.0, -900.0);
  fill(vertical);
  EXPECT_NEAR((solver.pressure_gradient_at(Vec3(0.03, 0.01, 0.06)) - vertical).norm(), 0.0, 1e-9);
  // void fraction: exact between cell centres, constant beyond the outermost centres
  const Vec3 inside(0.024, 0.011, 0.03);
  EXPECT_NEAR(solver.voidage_at(inside), 0.4 + 2.0 * inside[0] + 5.0 * inside[2], 1e-12);
  const Vec3 corner(0.0, 0.0, 0.0);
  const Vec3 c0 = f.grid.cell_centre(0, 0, 0);
  EXPECT_NEAR(solver.voidage_at(corner), 0.4 + 2.0 * c0[0] + 5.0 * c0[2], 1e-12);
}

}  // namespace
}  // namespace rodbed
