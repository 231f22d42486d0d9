// Parsing the --velocities argument of rodbed sweep: "first:last:step" or "a,b,c" (m/s).
#pragma once

#include <string>
#include <vector>

namespace rodbed::app {

std::vector<double> parse_velocity_list(const std::string& spec);

}  // namespace rodbed::app
