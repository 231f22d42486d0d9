// Mathematical constants used across subsystems.
#pragma once

#include <numbers>

namespace rodbed {

inline constexpr double kPi = std::numbers::pi;

}  // namespace rodbed
