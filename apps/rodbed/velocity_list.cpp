#include "velocity_list.hpp"

#include <cmath>
#include <sstream>

#include "rodbed/core/error.hpp"

namespace rodbed::app {

namespace {
double to_number(const std::string& s, const std::string& spec) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v) || v < 0) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw InputError("--velocities", spec,
                     "expected first:last:step or a comma-separated list of velocities >= 0 (m/s)");
  }
}
}  // namespace

std::vector<double> parse_velocity_list(const std::string& spec) {
  std::vector<double> out;
  if (spec.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ':')) parts.push_back(to_number(item, spec));
    if (parts.size() != 3 || parts[2] <= 0 || parts[1] < parts[0])
      throw InputError("--velocities", spec,
                       "expected first:last:step with step > 0, last >= first");
    const auto n = static_cast<long long>(std::floor((parts[1] - parts[0]) / parts[2] + 1e-9));
    for (long long i = 0; i <= n; ++i)
      out.push_back(std::round((parts[0] + static_cast<double>(i) * parts[2]) * 1e9) / 1e9);
  } else {
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(to_number(item, spec));
  }
  if (out.empty()) throw InputError("--velocities", spec, "no velocity given");
  return out;
}

}  // namespace rodbed::app
