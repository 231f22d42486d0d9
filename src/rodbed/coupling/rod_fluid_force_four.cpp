// RodFluidModel::evaluate for four rods at once. The drag-only Hoelzer-Sommerfeld law with a
// Di Felice correction (the HDF set) is written lane by lane as evaluate writes it for one rod
// (rod_fluid_force.cpp, drag_hoelzer_sommerfeld.cpp, voidage_di_felice.cpp; docs/model.md
// sections 8-9), its exp and log by simd4_math.hpp; it equals evaluate to rounding
// (test_rod_fluid_force_four.cpp). Every other model, and a build without AVX2, evaluates rod by
// rod.
#include <cstddef>

#include "rodbed/coupling/rod_fluid_force.hpp"
#include "rodbed/coupling/simd4_math.hpp"

namespace rodbed {

#if defined(__AVX2__) && defined(__FMA__)
namespace {

using simd4::D4;
using simd4::V4;

// One field of the four rods' shapes: a broadcast when they share one (a single-species bed).
template <typename Field>
D4 shape_field(const FourRodInputs& in, Field field) {
  const auto& s = in.shape;
  if (s[0] == s[1] && s[0] == s[2] && s[0] == s[3]) return simd4::splat((*s[0]).*field);
  return simd4::lanes((*s[0]).*field, (*s[1]).*field, (*s[2]).*field, (*s[3]).*field);
}

V4 transposed(const std::array<Vec3, 4>& v) {
  return {simd4::lanes(v[0].x(), v[1].x(), v[2].x(), v[3].x()),
          simd4::lanes(v[0].y(), v[1].y(), v[2].y(), v[3].y()),
          simd4::lanes(v[0].z(), v[1].z(), v[2].z(), v[3].z())};
}

void hdf_drag_four(const RodFluidModel& m, const FourRodInputs& in,
                   std::array<RodFluidForce, 4>& out) {
  using simd4::fma;
  using simd4::splat;
  using simd4::sqrt;
  const V4 slip = transposed(in.slip);
  const V4 axis = transposed(in.axis);
  const D4 one = splat(1.0);
  const D4 eps = simd4::min(
      simd4::max(simd4::lanes(in.eps[0], in.eps[1], in.eps[2], in.eps[3]), splat(m.min_voidage)),
      one);
  const D4 speed = sqrt(dot(slip, slip));
  const D4 eval_speed = simd4::max(speed, splat(m.min_slip));
  const simd4::Mask4 moving = speed > splat(m.min_slip);
  const V4 dir = select(moving, (one / speed) * slip, axis);
  const V4 cross = simd4::cross(dir, axis);
  const D4 sin_theta = simd4::min(one, sqrt(dot(cross, cross)));
  const D4 cos_theta = simd4::min(one, simd4::abs(dot(dir, axis)));
  const double rho = m.gas_density;
  const D4 re = splat(rho) * eval_speed * shape_field(in, &DragShape::equivalent_diameter) /
                splat(m.gas_viscosity);
  const D4 re_s = eps * re;  // seed Eq. 22

  // Hoelzer & Sommerfeld 2008, Eq. 11 (docs/model.md 8.1), as drag_coefficient writes it
  const D4 d = shape_field(in, &DragShape::diameter);
  const D4 end_area = splat(0.25 * kPi) * d * d;
  const D4 side = d * shape_field(in, &DragShape::shaft_length);
  const D4 inverse_area = shape_field(in, &DragShape::inverse_equivalent_area);
  const D4 inverse_crosswise = fma(side, sin_theta, end_area) * inverse_area;
  const D4 inverse_lengthwise =
      (splat(0.5) * shape_field(in, &DragShape::surface_area) - fma(side, cos_theta, end_area)) *
      inverse_area;
  const D4 newton = m.drag.hoelzer_log == LogBase::ln
                        ? shape_field(in, &DragShape::newton_term_ln)
                        : shape_field(in, &DragShape::newton_term_log10);
  const D4 inverse_re = one / re_s;
  const D4 cd =
      splat(8.0) * inverse_re * sqrt(inverse_lengthwise) +
      splat(16.0) * inverse_re * shape_field(in, &DragShape::inverse_sqrt_sphericity) +
      splat(3.0) * sqrt(inverse_re) * shape_field(in, &DragShape::inverse_sphericity_pow_3_4) +
      newton * inverse_crosswise;

  // Di Felice: G = eps^-beta, beta = 3.7 - 0.65 exp(-(1.5 - log Re_s)^2 / 2) (docs/model.md 9)
  const D4 l = m.voidage.di_felice_log == LogBase::log10
                   ? simd4::log(re_s) * splat(0.43429448190325182765)  // 1 / ln 10
                   : simd4::log(re_s);
  const D4 gap = splat(1.5) - l;
  const D4 beta = splat(3.7) - splat(0.65) * simd4::exp(splat(-0.5) * gap * gap);
  D4 g = simd4::exp(-(beta * simd4::log(eps)));
  if (m.voidage.id == VoidageId::di_felice_ergun) {
    // the smaller of Di Felice's and Ergun's (seed Eq. 30): 4 / (3 phi eps^2)
    // (150 (1 - eps) / (phi Re_s) + 1.75) / C_D, in one division
    const D4 phi = shape_field(in, &DragShape::sphericity);
    const D4 ergun = splat(4.0) * (splat(150.0) * (one - eps) * inverse_re / phi + splat(1.75)) /
                     (splat(3.0) * phi * eps * eps * cd);
    g = simd4::select(ergun < g, ergun, g);
  }
  // F_d = 1/2 rho C_D A_e eps^2 |u_r| u_r G (docs/model.md section 9)
  const D4 per_slip = splat(0.5 * rho) * cd * shape_field(in, &DragShape::equivalent_area) * eps *
                      eps * eval_speed * g;
  const V4 drag = per_slip * slip;

  // the eight outputs stored by lane (by_lane[output][rod]), then into the four records
  alignas(32) double by_lane[8][4];
  const D4 fields[8] = {re_s, cos_theta, cd, g, per_slip, drag.x, drag.y, drag.z};
  for (int f = 0; f < 8; ++f) simd4::store(by_lane[f], fields[f]);
  for (std::size_t q = 0; q < 4; ++q) {
    RodFluidForce& r = out[q];
    r = RodFluidForce{};
    r.reynolds = by_lane[0][q];
    r.cos_theta = by_lane[1][q];
    r.drag_coefficient = by_lane[2][q];
    r.voidage_factor = by_lane[3][q];
    r.drag_per_slip = by_lane[4][q];
    r.drag = Vec3(by_lane[5][q], by_lane[6][q], by_lane[7][q]);
  }
}

}  // namespace
#endif

bool RodFluidModel::has_four_rod_kernel() const {
#if defined(__AVX2__) && defined(__FMA__)
  return lift == LiftId::off && torque == TorqueId::off &&
         drag.id == DragLawId::hoelzer_sommerfeld &&
         (voidage.id == VoidageId::di_felice_ergun || voidage.id == VoidageId::di_felice);
#else
  return false;
#endif
}

void RodFluidModel::evaluate_four(const FourRodInputs& in,
                                  std::array<RodFluidForce, 4>& out) const {
#if defined(__AVX2__) && defined(__FMA__)
  if (has_four_rod_kernel()) {
    hdf_drag_four(*this, in, out);
    return;
  }
#endif
  for (std::size_t q = 0; q < 4; ++q)
    out[q] = evaluate(in.slip[q], in.axis[q], in.eps[q], *in.shape[q]);
}

}  // namespace rodbed
