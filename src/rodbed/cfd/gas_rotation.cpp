#include "rodbed/cfd/gas_rotation.hpp"

#include <array>

namespace rodbed {

std::vector<Vec3> cell_gas_rotation(const GasFields& f) {
  // over the stored cells; at the outer layer of a cut grid's ghosts the differences are
  // one-sided (the caller refreshes those cells from their owners)
  const Grid& g = f.grid;
  const Vec3 h = g.spacing();
  const auto& lo = g.stored.lo;
  const auto& hi = g.stored.hi;
  std::vector<Vec3> centre(g.cells());
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) centre[g.index(i, j, k)] = f.cell_velocity(i, j, k);
  std::vector<Vec3> out(g.cells(), Vec3::Zero());
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        // grad[e] = d u / d x_e at the centre
        std::array<Vec3, 3> grad{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        for (std::size_t e = 0; e < 3; ++e) {
          if (g.n[e] < 2) continue;
          std::array<int, 3> below = c, above = c;
          below[e] = c[e] > lo[e] ? c[e] - 1 : c[e];
          above[e] = c[e] < hi[e] - 1 ? c[e] + 1 : c[e];
          if (above[e] == below[e]) continue;
          grad[e] = (centre[g.index(above[0], above[1], above[2])] -
                     centre[g.index(below[0], below[1], below[2])]) /
                    (static_cast<double>(above[e] - below[e]) * h[static_cast<int>(e)]);
        }
        const Vec3 curl(grad[1].z() - grad[2].y(), grad[2].x() - grad[0].z(),
                        grad[0].y() - grad[1].x());
        out[g.index(i, j, k)] = 0.5 * curl;
      }
  return out;
}

}  // namespace rodbed
