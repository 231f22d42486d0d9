#include "rodbed/coupling/drag_sanjeevi.hpp"

#include <cmath>

namespace rodbed::sanjeevi {
namespace {

struct Coefficients {
  double a1, a2, a3, a4, a5;
};
// Mahajan et al. 2018, Table 4.
constexpr Coefficients kEndOn{24.48, 3.965, 0.41, 0.0005, 0.15};
constexpr Coefficients kBroadside{31.89, 5.519, 0.229, 0.0032, 1.089};

// Mahajan et al. 2018, Eq. 26.
double fit(const Coefficients& a, double re) {
  const double decay = std::exp(-a.a4 * re);
  return (a.a1 / re + a.a2 / std::pow(re, a.a3)) * decay + a.a5 * (1.0 - decay);
}

}  // namespace

double drag_end_on(double re) {
  return fit(kEndOn, re);
}
double drag_broadside(double re) {
  return fit(kBroadside, re);
}

double drag_coefficient(double re, double sin_theta) {
  const double c0 = drag_end_on(re);
  return c0 + (drag_broadside(re) - c0) * sin_theta * sin_theta;
}

}  // namespace rodbed::sanjeevi
