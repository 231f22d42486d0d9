#include "rodbed/case/closure_shapes.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rodbed/case/coupling_models.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {

namespace {

struct FittedClosure {
  const char* key;
  std::string model;
  const char* fitted_for;
  double aspect_ratio;
};

// The closures the case selects that hold for one shape only (the loader has checked the
// names against the registries already).
std::vector<FittedClosure> shape_specific_closures(const CouplingSpec& s) {
  std::vector<FittedClosure> out;
  constexpr double sanjeevi_ar = 4.0, zastawny_ar = 2.5;
  const char* rod = "the spherocylinder of aspect ratio 4 (Sanjeevi et al. 2018)";
  const char* spheroid = "the prolate spheroid of aspect ratio 2.5 (Zastawny et al. 2012)";
  const DragLawId drag = find_model(drag_laws(), s.drag, "coupling.drag");
  const LiftId lift = find_model(lift_models(), s.lift, "coupling.lift");
  const TorqueId torque = find_model(torque_models(), s.torque, "coupling.torque");
  if (drag == DragLawId::sanjeevi)
    out.push_back({"coupling.drag", s.drag + " drag", rod, sanjeevi_ar});
  if (lift == LiftId::anisotropic_drag)
    out.push_back({"coupling.lift", s.lift + " lift (Sanjeevi C_D0, C_D90)", rod, sanjeevi_ar});
  if (lift == LiftId::zastawny)
    out.push_back({"coupling.lift", s.lift + " lift", spheroid, zastawny_ar});
  if (torque == TorqueId::zastawny)
    out.push_back({"coupling.torque", s.torque + " pitching torque", spheroid, zastawny_ar});
  return out;
}

}  // namespace

std::vector<std::string> check_closure_shapes(const Case& c) {
  std::vector<std::string> warnings;
  if (!c.coupling.enabled || !c.gas.enabled) return warnings;
  for (const FittedClosure& m : shape_specific_closures(c.coupling)) {
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      const ParticleSpec& p = c.particles[i];
      const double ar = p.length / p.diameter;
      const double off = std::abs(ar / m.aspect_ratio - 1.0);
      if (off <= kShapeTolerance) continue;
      const std::string what = fmt::format(
          "{} is fitted for {}; particles[{}] ('{}') has aspect ratio {:.3g} ({:.0f} % off, "
          "more than {:.0f} %)",
          m.model, m.fitted_for, i, p.name, ar, 100 * off, 100 * kShapeTolerance);
      if (!c.coupling.allow_shape_mismatch)
        throw InputError(c.source_file, m.key,
                         what + fmt::format("; allowed aspect ratio [{:g}, {:g}], or set "
                                            "coupling.allow_shape_mismatch: true to apply it "
                                            "anyway",
                                            m.aspect_ratio * (1 - kShapeTolerance),
                                            m.aspect_ratio * (1 + kShapeTolerance)));
      warnings.push_back(fmt::format("{}: {} (coupling.allow_shape_mismatch: true)", m.key, what));
    }
  }
  return warnings;
}

}  // namespace rodbed
