#include "rodbed/coupling/lift_torque_zastawny.hpp"

#include <algorithm>
#include <cmath>

namespace rodbed::zastawny {
namespace {

struct Fit {
  double k1, k2, k3, k4, k5, k6, k7, k8, k9, k10;
};
// Zastawny et al. 2012, AR 2.5 coefficient tables (docs/model.md section 10).
constexpr Fit kLift{6.079, 0.898, 0.704, -0.028, 1.067, 0.0025, 0.818, 1.049, 0.0, 0.0};
constexpr Fit kTorque{2.078, 0.279, 0.372, 0.018, 0.98, 0.0, 0.0, 1.0, 0.0, 0.0};

double evaluate(const Fit& f, double re, double sin_theta, double cos_theta) {
  re = std::max(re, kMinimumReynolds);
  const double magnitude = f.k1 / std::pow(re, f.k2) + f.k3 / std::pow(re, f.k4);
  return magnitude * std::pow(sin_theta, f.k5 + f.k6 * std::pow(re, f.k7)) *
         std::pow(cos_theta, f.k8 + f.k9 * std::pow(re, f.k10));
}

}  // namespace

double lift_coefficient(double re, double sin_theta, double cos_theta) {
  return evaluate(kLift, re, sin_theta, cos_theta);
}

double torque_coefficient(double re, double sin_theta, double cos_theta) {
  return evaluate(kTorque, re, sin_theta, cos_theta);
}

}  // namespace rodbed::zastawny
