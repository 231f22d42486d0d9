// Internal to the gas solver: the momentum equations of the three velocity components on
// the staggered grid, their face topology (fixed once) and the explicit stress terms.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/cfd/staggered_layout.hpp"

namespace rodbed::detail {

// Momentum equation of face f of one component (faces of the stored cells, cfd/grid.hpp):
//   ap[f] u_f = sum_dir a[dir][f] u_nb(dir) + b[f] - eps_f V (p_+ - p_-) / h
// Neighbour dir is -x, +x, -y, +y, -z, +z; a is zero where the neighbour lies outside the
// face lattice (boundary rules are folded into ap and b). Fixed faces have unknown[f] == 0.
struct FaceSystem {
  staggered::Index3 dims{};
  std::array<std::size_t, 3> stride{};
  std::vector<char> unknown;
  // Faces this process owns (gas_halo.hpp), and those of them it solves (owned and unknown);
  // the others are ghosts, copies of a neighbour's. Every face in one process.
  std::vector<char> owned, solved;
  std::vector<std::ptrdiff_t> cell_lo, cell_hi;  // cells on either side; -1 where none
  std::vector<double> ap, b, eps;
  std::array<std::vector<double>, 6> a;
};

struct MomentumSystem {
  std::array<FaceSystem, 3> comp;
  std::array<std::vector<double>, 3> flux;  // eps u A (m^3/s) on every face, previous step
  // Explicit stress parts (see gas_stress.cpp): per cell eps mu (du_d/dx_d - 2/3 div u);
  // on the edges of the pair (d, e) the void fraction and eps mu du_e/dx_d.
  std::array<std::vector<double>, 3> normal_stress;
  std::array<staggered::Index3, 3> edge_dims{};
  std::array<std::vector<double>, 3> edge_eps;
  std::array<std::array<std::vector<double>, 3>, 3> shear;
};

// Shares of the two cells (below and above a face of component d at index m of n) in the face's
// momentum control volume, in cells. equation_share: what the face's equation integrates (the
// first z face reaches down to the inlet: 1 + 1/2; the outlet face carries the top cell's values
// over a whole cell, half of it a ghost above the outlet). domain_share: the part of that inside
// the box, plus the half cells between the side walls and the first centres (fixed faces), so
// that the shares of every cell add up to 1 (docs/model.md section 12).
struct CvShare {
  double lo = 0, hi = 0;
};
CvShare equation_share(int d, int m, int n);
CvShare domain_share(int d, int m, int n);

// Edge lattices are shared by a pair of directions: (x,y) -> 0, (x,z) -> 1, (y,z) -> 2.
inline int edge_pair(int d, int e) {
  return d + e - 1;
}

inline std::array<std::size_t, 3> strides(const staggered::Index3& dims) {
  const auto nx = static_cast<std::size_t>(dims[0]);
  const auto ny = static_cast<std::size_t>(dims[1]);
  return {1, nx, nx * ny};
}

// The explicit stress terms (gas_stress.cpp) in two parts, so that they can share a parallel
// region with the assembly that reads them: size_stress_terms on one thread, then
// fill_stress_terms by every thread of a region (its loops shared; done for every thread once
// the region's next barrier is passed). update_stress_terms does both in a region of its own.
void size_stress_terms(const GasFields& fields, MomentumSystem& m);
void fill_stress_terms(const GasFields& fields, const Vec3& h, double mu, MomentumSystem& m);
void update_stress_terms(const GasFields& fields, const Vec3& h, double mu, MomentumSystem& m);

}  // namespace rodbed::detail
