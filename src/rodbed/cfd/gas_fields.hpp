// The gas state on a staggered (MAC) grid: pressure, void fraction and exchange terms at cell
// centres; each velocity component on the faces normal to it. u has (nx+1) ny nz values,
// v has nx (ny+1) nz, w has nx ny (nz+1); face (i, j, k) of u is the face at x = i dx.
// This is what the coupling fills and reads, what snapshots show and what checkpoints store.
#pragma once

#include <vector>

#include "rodbed/cfd/grid.hpp"

namespace rodbed {

struct GasFields {
  Grid grid;
  std::vector<double> u, v, w;  // interstitial gas velocity on faces (m/s)
  // cell centres (Pa), includes the hydrostatic part; the bottom row's value is the pressure at
  // the inlet plane (its first z face's control volume reaches down to the inlet)
  std::vector<double> pressure;
  std::vector<double> voidage;      // eps at cell centres, current step
  std::vector<double> voidage_old;  // eps at the previous gas step (for d eps / dt)
  // Momentum exchange from the rods, per cell: the gas feels -K (u_f - u_s) + explicit,
  // with K the implicit coefficient (kg/m^3/s), u_s the mean rod velocity of the cell, and
  // explicit a force density (N/m^3) for the parts not written implicitly (e.g. lift).
  std::vector<double> exchange_coefficient;
  std::vector<Vec3> solids_velocity;
  std::vector<Vec3> explicit_source;

  explicit GasFields(const Grid& g = Grid());
  // Where face (i, j, k) of u, v or w (global indices: the faces of the stored cells) is held.
  [[nodiscard]] std::size_t u_index(int i, int j, int k) const { return face_index(0, i, j, k); }
  [[nodiscard]] std::size_t v_index(int i, int j, int k) const { return face_index(1, i, j, k); }
  [[nodiscard]] std::size_t w_index(int i, int j, int k) const { return face_index(2, i, j, k); }
  [[nodiscard]] std::size_t face_index(int d, int i, int j, int k) const {
    const auto& lo = grid.stored.lo;
    const auto e = grid.stored_extent();
    return linear_index(i - lo[0], j - lo[1], k - lo[2], e[0] + (d == 0 ? 1 : 0),
                        e[1] + (d == 1 ? 1 : 0));
  }
  // Interstitial gas velocity at the centre of cell (i, j, k), averaged from its faces.
  [[nodiscard]] Vec3 cell_velocity(int i, int j, int k) const;
  // The velocity the cell's exchange -K (u - u_s) acts on in the gas's momentum equations: the
  // cell velocity, except the vertical component in the bottom row, whose exchange the first z
  // face above the inlet takes whole (docs/model.md section 12).
  [[nodiscard]] Vec3 exchange_velocity(int i, int j, int k) const;
};

}  // namespace rodbed
