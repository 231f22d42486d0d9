// Checks of a checkpoint's contents that need no case: values a rodbed run can have written
// (finite numbers, unit quaternions, unique rod IDs, contacts between rods that exist). A file
// that fails one was damaged or edited; continuing from it would fail later and obscurely (a
// NaN spreading through the bed, a negative void fraction), so it is refused when read.
#pragma once

#include <string>

#include "rodbed/io/checkpoint.hpp"

namespace rodbed {

// |q| may differ from 1 by this much. A run renormalises every quaternion each step, leaving
// | |q|^2 - 1 | at round-off (~1e-16, see renormalise() in dem/rigid_body.hpp); 1e-6 is the
// bound renormalise() itself treats as round-off. A larger deviation would scale the rod's
// axis by |q|^2 and is not something rodbed writes.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

// Throws InputError(PATH, dataset, what is wrong) at the first problem found.
void check_checkpoint_contents(const std::string& path, const Checkpoint& c);

}  // namespace rodbed
