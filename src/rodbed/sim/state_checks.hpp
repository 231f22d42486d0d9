// Checks that a checkpoint fits the case it is loaded for: the same rod species and counts,
// rods inside the case's box, wall contacts on the case's walls, the same gas grid, and (for a
// run's state) a time before time.end. What the file holds on its own is checked when it is
// read (io/checkpoint_checks.hpp).
#pragma once

#include <cstddef>
#include <string>

#include "rodbed/case/case.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace rodbed {

// The kind of state a checkpoint holds ("packed" or "run"; files without one are a run's).
[[nodiscard]] std::string state_kind_of(const Checkpoint& ck);

// Throws InputError naming PATH and what does not fit. N_WALLS: the walls the case has.
void check_state_fits_case(const std::string& path, const Checkpoint& ck, const Case& c,
                           std::size_t n_walls);

}  // namespace rodbed
