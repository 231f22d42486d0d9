#include "rodbed/shape/spherocylinder.hpp"

#include <cmath>

#include "rodbed/core/constants.hpp"

namespace rodbed {

double Spherocylinder::volume() const {
  const double r = radius;
  return kPi * r * r * shaft_length + 4.0 / 3.0 * kPi * r * r * r;
}

double Spherocylinder::surface_area() const {
  return 2.0 * kPi * radius * shaft_length + 4.0 * kPi * radius * radius;
}

double Spherocylinder::equivalent_diameter() const {
  return std::cbrt(6.0 * volume() / kPi);
}

double Spherocylinder::sphericity() const {
  const double de = equivalent_diameter();
  return kPi * de * de / surface_area();
}

// Cylinder (1/2 m R^2) plus two caps that together form one sphere (2/5 m R^2).
double Spherocylinder::axial_inertia(double density) const {
  const double r = radius;
  return kPi * density * (0.5 * std::pow(r, 4) * shaft_length + 8.0 / 15.0 * std::pow(r, 5));
}

// Cylinder about its centre plus two hemispheres shifted by L/2 + 3R/8 (parallel axes).
double Spherocylinder::transverse_inertia(double density) const {
  const double r = radius;
  const double l = shaft_length;
  return kPi * density *
         (r * r * l * l * l / 12.0 + 0.75 * std::pow(r, 4) * l + r * r * r * l * l / 3.0 +
          8.0 / 15.0 * std::pow(r, 5));
}

}  // namespace rodbed
