// The shape-specific closures are fitted for one rod shape each (docs/model.md sections 8.2, 10):
// Sanjeevi's drag (and the anisotropic_drag lift built from it) for the aspect-ratio-4
// spherocylinder, Zastawny's lift and pitching torque for the aspect-ratio-2.5 prolate
// spheroid. A case that applies one to a species whose aspect ratio L_p / d_p is more than 10 %
// off (spheres included) is refused, unless coupling.allow_shape_mismatch is true; then the
// mismatches come back as warnings.
#pragma once

#include <string>
#include <vector>

#include "rodbed/case/case.hpp"

namespace rodbed {

inline constexpr double kShapeTolerance = 0.10;  // relative aspect-ratio mismatch allowed

// Throws InputError naming the closure's key (coupling.drag, coupling.lift or coupling.torque)
// for the first mismatch, or, with coupling.allow_shape_mismatch, returns one warning per
// mismatched closure and species. Nothing is checked when the coupling is off.
std::vector<std::string> check_closure_shapes(const Case& c);

}  // namespace rodbed
