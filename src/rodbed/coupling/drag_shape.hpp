// The shape quantities the drag, lift and torque correlations need, computed once per rod
// species (docs/model.md sections 1-2). Every correlation is referred to the
// volume-equivalent sphere: length d_e, area A_e = pi d_e^2 / 4.
#pragma once

#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {

struct DragShape {
  double diameter = 0;             // d_p (m)
  double shaft_length = 0;         // L = L_p - d_p (m)
  double volume = 0;               // V_p (m^3)
  double surface_area = 0;         // A_p (m^2)
  double equivalent_diameter = 0;  // d_e (m)
  double equivalent_area = 0;      // A_e = pi d_e^2 / 4 (m^2)
  double sphericity = 0;           // phi = pi d_e^2 / A_p
  // Hoelzer-Sommerfeld's terms of phi alone (drag_hoelzer_sommerfeld.cpp), computed here once:
  // two powers and a logarithm per rod and gas step were a third of the drag's cost.
  double sqrt_sphericity = 0;     // phi^(1/2)
  double sphericity_pow_3_4 = 0;  // phi^(3/4)
  double newton_term_ln = 0;      // 0.42 10^(0.4 (-ln phi)^0.2)
  double newton_term_log10 = 0;   // 0.42 10^(0.4 (-log10 phi)^0.2)
  // Reciprocals, so that the coefficient takes one division per rod instead of six.
  double inverse_equivalent_area = 0;     // 1 / A_e
  double inverse_sqrt_sphericity = 0;     // phi^(-1/2)
  double inverse_sphericity_pow_3_4 = 0;  // phi^(-3/4)

  static DragShape of(const Spherocylinder& s) {
    DragShape d;
    d.diameter = s.diameter();
    d.shaft_length = s.shaft_length;
    d.volume = s.volume();
    d.surface_area = s.surface_area();
    d.equivalent_diameter = s.equivalent_diameter();
    d.equivalent_area = 0.25 * kPi * d.equivalent_diameter * d.equivalent_diameter;
    d.sphericity = s.sphericity();
    // (-ln phi)^0.2 in Hoelzer-Sommerfeld has an infinite slope at phi = 1: a sphere whose
    // computed phi is 1 - 1e-16 would get a Newton term 0.08 % off. Snap round-off to 1.
    if (d.sphericity > 1.0 - 1e-12) d.sphericity = 1.0;
    d.sqrt_sphericity = std::sqrt(d.sphericity);
    d.sphericity_pow_3_4 = std::pow(d.sphericity, 0.75);
    d.newton_term_ln = 0.42 * std::pow(10.0, 0.4 * std::pow(-std::log(d.sphericity), 0.2));
    d.newton_term_log10 = 0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(d.sphericity), 0.2));
    d.inverse_equivalent_area = 1.0 / d.equivalent_area;
    d.inverse_sqrt_sphericity = 1.0 / d.sqrt_sphericity;
    d.inverse_sphericity_pow_3_4 = 1.0 / d.sphericity_pow_3_4;
    return d;
  }
  static DragShape of_rod(double radius, double shaft_length) {
    return of(Spherocylinder{radius, shaft_length});
  }
};

}  // namespace rodbed
