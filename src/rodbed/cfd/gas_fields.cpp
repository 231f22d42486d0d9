#include "rodbed/cfd/gas_fields.hpp"

namespace rodbed {

GasFields::GasFields(const Grid& g) : grid(g) {
  const auto e = g.stored_extent();
  const auto nx = static_cast<std::size_t>(e[0]);
  const auto ny = static_cast<std::size_t>(e[1]);
  const auto nz = static_cast<std::size_t>(e[2]);
  u.assign((nx + 1) * ny * nz, 0.0);
  v.assign(nx * (ny + 1) * nz, 0.0);
  w.assign(nx * ny * (nz + 1), 0.0);
  pressure.assign(nx * ny * nz, 0.0);
  voidage.assign(nx * ny * nz, 1.0);
  voidage_old.assign(nx * ny * nz, 1.0);
  exchange_coefficient.assign(nx * ny * nz, 0.0);
  solids_velocity.assign(nx * ny * nz, Vec3::Zero());
  explicit_source.assign(nx * ny * nz, Vec3::Zero());
}

Vec3 GasFields::cell_velocity(int i, int j, int k) const {
  return {0.5 * (u[u_index(i, j, k)] + u[u_index(i + 1, j, k)]),
          0.5 * (v[v_index(i, j, k)] + v[v_index(i, j + 1, k)]),
          0.5 * (w[w_index(i, j, k)] + w[w_index(i, j, k + 1)])};
}

Vec3 GasFields::exchange_velocity(int i, int j, int k) const {
  Vec3 velocity = cell_velocity(i, j, k);
  if (k == 0 && grid.n[2] > 1) velocity.z() = w[w_index(i, j, 1)];
  return velocity;
}

}  // namespace rodbed
