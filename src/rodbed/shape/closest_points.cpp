#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

ShaftClosestPoints closest_points(const Vec3& r_i, const Vec3& p_i, double half_shaft_i,
                                  const Vec3& r_j, const Vec3& p_j, double half_shaft_j) {
  double t_i = 0;
  double t_j = 0;
  closest_shaft_parameters(r_j - r_i, p_i, half_shaft_i, p_j, half_shaft_j, t_i, t_j);
  ShaftClosestPoints out;
  out.lambda = half_shaft_i > 0 ? t_i / half_shaft_i : 0.0;
  out.psi = half_shaft_j > 0 ? t_j / half_shaft_j : 0.0;
  out.point_i = r_i + t_i * p_i;
  out.point_j = r_j + t_j * p_j;
  out.distance = (out.point_j - out.point_i).norm();
  return out;
}

}  // namespace rodbed
