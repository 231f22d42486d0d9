// The rodbed version string, set by CMake from the project version.
#pragma once

namespace rodbed {

inline constexpr const char* kVersion = RODBED_VERSION;

}  // namespace rodbed
