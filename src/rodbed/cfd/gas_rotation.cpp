#include "rodbed/cfd/gas_rotation.hpp"

#include <array>

namespace rodbed {

std::vector<Vec3> cell_gas_rotation(const GasFields& f) {
  const Grid& g = f.grid;
  const Vec3 h = g.spacing();
  std::vector<Vec3> centre(g.cells());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) centre[g.index(i, j, k)] = f.cell_velocity(i, j, k);
  std::vector<Vec3> out(g.cells(), Vec3::Zero());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        // grad[e] = d u / d x_e at the centre
        std::array<Vec3, 3> grad{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        for (std::size_t e = 0; e < 3; ++e) {
          const int n = g.n[e];
          if (n < 2) continue;
          std::array<int, 3> lo = c, hi = c;
          lo[e] = c[e] > 0 ? c[e] - 1 : c[e];
          hi[e] = c[e] < n - 1 ? c[e] + 1 : c[e];
          grad[e] = (centre[g.index(hi[0], hi[1], hi[2])] - centre[g.index(lo[0], lo[1], lo[2])]) /
                    (static_cast<double>(hi[e] - lo[e]) * h[static_cast<int>(e)]);
        }
        const Vec3 curl(grad[1].z() - grad[2].y(), grad[2].x() - grad[0].z(),
                        grad[0].y() - grad[1].x());
        out[g.index(i, j, k)] = 0.5 * curl;
      }
  return out;
}

}  // namespace rodbed
