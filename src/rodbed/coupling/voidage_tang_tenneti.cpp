#include "rodbed/coupling/voidage_tang_tenneti.hpp"

#include <cmath>

namespace rodbed::tang {

double force(double eps, double re_s) {
  const double phi = 1.0 - eps;
  const double eps4 = std::pow(eps, 4);
  return 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi)) +
         (0.11 * phi * (1.0 + phi) - 0.00456 / eps4 +
          (0.169 * eps + 0.0644 / eps4) * std::pow(re_s, -0.343)) *
             re_s;
}

double factor(double eps, double re_s) {
  return force(eps, re_s) / force(1.0, re_s);
}

}  // namespace rodbed::tang

namespace rodbed::tenneti {

double isolated(double re_s) {
  return re_s < 1000.0 ? 1.0 + 0.15 * std::pow(re_s, 0.687) : 0.44 * re_s / 24.0;
}

double force(double eps, double re_s) {
  const double phi = 1.0 - eps;
  const double eps3 = eps * eps * eps;
  const double phi3 = phi * phi * phi;
  return isolated(re_s) / eps3 + 5.81 * phi / eps3 + 0.48 * std::cbrt(phi) / (eps3 * eps) +
         phi3 * re_s * (0.95 + 0.61 * phi3 / (eps * eps));
}

double factor(double eps, double re_s) {
  return force(eps, re_s) / isolated(re_s);
}

}  // namespace rodbed::tenneti
