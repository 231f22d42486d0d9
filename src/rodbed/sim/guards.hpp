// Run-time guards: a state with NaN, a rod outside the domain or an overlap above the case's
// limit is not physical any more; the run stops with a message instead of producing garbage.
#pragma once

#include <optional>
#include <string>

#include "rodbed/case/case.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed {

// The first rod with a non-finite position, velocity or angular velocity: cheap enough for
// every gas step, so that such a state never reaches the gas solve.
std::optional<std::string> find_non_finite_rod(const DemSystem& dem);

// A description of the first problem found, or nothing when the state is sound.
std::optional<std::string> find_state_problem(const Case& c, const DemSystem& dem);

}  // namespace rodbed
