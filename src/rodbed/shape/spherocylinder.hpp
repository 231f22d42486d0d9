// Geometry and mass properties of a spherocylinder (a cylinder of shaft length L capped by two
// hemispheres of radius R). A sphere is the case L = 0. The body axis is y (as in Table 3 of
// Mahajan et al. 2018): I_yy is the axial moment, I_xx = I_zz the transverse one.
#pragma once

namespace rodbed {

struct Spherocylinder {
  double radius = 0;        // R = d_p / 2
  double shaft_length = 0;  // L = L_p - d_p (distance between the two cap centres)

  static Spherocylinder from_total_length(double diameter, double total_length) {
    return {0.5 * diameter, total_length - diameter};
  }
  [[nodiscard]] double diameter() const { return 2.0 * radius; }
  [[nodiscard]] double total_length() const { return shaft_length + 2.0 * radius; }
  [[nodiscard]] double volume() const;
  [[nodiscard]] double surface_area() const;
  [[nodiscard]] double equivalent_diameter() const;  // d_e = (6 V / pi)^(1/3)
  [[nodiscard]] double sphericity() const;           // pi d_e^2 / A_p
  // Moments of inertia for density rho (docs/model.md section 2, corrected).
  [[nodiscard]] double axial_inertia(double density) const;       // I_yy
  [[nodiscard]] double transverse_inertia(double density) const;  // I_xx = I_zz
};

}  // namespace rodbed
