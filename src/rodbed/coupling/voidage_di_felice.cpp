#include "rodbed/coupling/voidage_di_felice.hpp"

#include <cmath>

namespace rodbed::di_felice {

double exponent(double re_s, LogBase log) {
  const double l = log == LogBase::log10 ? std::log10(re_s) : std::log(re_s);
  return 3.7 - 0.65 * std::exp(-0.5 * (1.5 - l) * (1.5 - l));
}

double factor(double eps, double re_s, LogBase log) {
  return std::pow(eps, -exponent(re_s, log));
}

}  // namespace rodbed::di_felice

namespace rodbed::ergun {

double drag_product(double eps, double re_s, double sphericity) {
  return 4.0 / (3.0 * sphericity * eps * eps) * (150.0 * (1.0 - eps) / (sphericity * re_s) + 1.75);
}

}  // namespace rodbed::ergun
