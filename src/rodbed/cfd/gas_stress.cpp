// The explicit part of the viscous stress of the volume-averaged gas (Mahajan 2018, Eq. 19):
// div(eps tau) with tau = mu (grad u + grad u^T) - 2/3 mu (div u) I. The Laplacian
// div(eps mu grad u) is implicit in the momentum matrix; the transpose and dilatation terms
// come from the current velocities. They vanish for uniform eps and divergence-free flow and
// matter where eps varies. This file fills the cell and edge values they are built from.
#include <algorithm>
#include <array>
#include <utility>

#include "rodbed/cfd/momentum_system.hpp"

namespace rodbed::detail {

using staggered::Index3;

namespace {

// The edge lattice of the pair (p, q): one more point than cells along p and q.
Index3 edge_dims(const Index3& n, int p, int q) {
  Index3 dims = n;
  dims[static_cast<std::size_t>(p)] += 1;
  dims[static_cast<std::size_t>(q)] += 1;
  return dims;
}

constexpr std::array<std::pair<int, int>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};

}  // namespace

void size_stress_terms(const GasFields& fields, MomentumSystem& m) {
  const Index3 n = fields.grid.stored_extent();
  for (auto& t : m.normal_stress) t.resize(fields.grid.cells());
  for (const auto& [p, q] : kPairs) {
    const auto pair = static_cast<std::size_t>(edge_pair(p, q));
    const Index3 dims = edge_dims(n, p, q);
    const std::size_t count = staggered::count(dims);
    // the shear stays zero on the edges at the d boundaries, which fill_stress_terms skips:
    // cleared only when the lattice changes
    const bool same_lattice = m.edge_dims[pair] == dims && m.edge_eps[pair].size() == count;
    m.edge_dims[pair] = dims;
    m.edge_eps[pair].resize(count);
    for (const auto& [d, e] : {std::pair{p, q}, std::pair{q, p}}) {
      auto& sh = m.shear[static_cast<std::size_t>(d)][static_cast<std::size_t>(e)];
      if (!same_lattice || sh.size() != count) sh.assign(count, 0.0);
    }
  }
}

void fill_stress_terms(const GasFields& fields, const Vec3& h, double mu, MomentumSystem& m) {
  // the stored block (global cell lo + local index); on a cut grid the values at its outer
  // layer use clamped neighbours, and only the faces of owned cells read them. The loops run
  // along x rows with the rows' offsets computed once (per point, the index arithmetic cost
  // more than the few loads and multiplies); each point's arithmetic is as it was.
  const Index3 n = fields.grid.stored_extent();
  const Index3 origin = fields.grid.stored.lo;
  const Index3 whole = fields.grid.n;
  const double* eps = fields.voidage.data();
  const std::array<const double*, 3> vel{fields.u.data(), fields.v.data(), fields.w.data()};
  const auto nx = static_cast<std::size_t>(n[0]);
  // cells: eps mu (du_d/dx_d - 2/3 div u)
  staggered::for_each_row_shared(n, [&](int j, int k) {
    const std::size_t c0 = staggered::linear(n, {0, j, k});
    std::array<const double*, 3> lo{}, hi{};
    for (std::size_t q = 0; q < 3; ++q) {
      const auto& fs = m.comp[q];
      lo[q] = vel[q] + staggered::linear(fs.dims, {0, j, k});
      hi[q] = lo[q] + fs.stride[q];
    }
    double* s0 = m.normal_stress[0].data() + c0;
    double* s1 = m.normal_stress[1].data() + c0;
    double* s2 = m.normal_stress[2].data() + c0;
    const double* e = eps + c0;
    for (std::size_t i = 0; i < nx; ++i) {
      const double du0 = (hi[0][i] - lo[0][i]) / h[0];
      const double du1 = (hi[1][i] - lo[1][i]) / h[1];
      const double du2 = (hi[2][i] - lo[2][i]) / h[2];
      const double div = du0 + du1 + du2;
      s0[i] = e[i] * mu * (du0 - 2.0 / 3.0 * div);
      s1[i] = e[i] * mu * (du1 - 2.0 / 3.0 * div);
      s2[i] = e[i] * mu * (du2 - 2.0 / 3.0 * div);
    }
  });
  // edges of each pair: mean eps of the (up to) four cells around the edge, (a, b) in
  // {-1, 0}^2 in that order; along x the two cells' indices clamped into the row
  for (const auto& pair_axes : kPairs) {
    const int p = pair_axes.first, q = pair_axes.second;  // (the lambda below captures them)
    const Index3 dims = edge_dims(n, p, q);
    double* ee = m.edge_eps[static_cast<std::size_t>(edge_pair(p, q))].data();
    const auto ex = static_cast<std::size_t>(dims[0]);
    staggered::for_each_row_shared(dims, [&](int j, int k) {
      // the rows of cells at the four (a, b), with x taken from the edge's i (p != 0) or
      // from i - 1 and i (p == 0)
      std::array<const double*, 4> row{};
      int r = 0;
      for (int a = -1; a <= 0; ++a)
        for (int b = -1; b <= 0; ++b) {
          Index3 c = staggered::shifted(staggered::shifted(Index3{0, j, k}, p, a), q, b);
          c[1] = std::clamp(c[1], 0, n[1] - 1);
          c[2] = std::clamp(c[2], 0, n[2] - 1);
          row[static_cast<std::size_t>(r++)] = eps + staggered::linear(n, {0, c[1], c[2]});
        }
      double* out = ee + staggered::linear(dims, {0, j, k});
      if (p != 0) {
        for (std::size_t i = 0; i < ex; ++i)
          out[i] = 0.25 * (((row[0][i] + row[1][i]) + row[2][i]) + row[3][i]);
        return;
      }
      // p == 0: a shifts x; rows 0, 1 take x = i - 1, rows 2, 3 x = i (each clamped)
      const auto last = static_cast<std::ptrdiff_t>(nx) - 1;
      for (std::size_t i = 0; i < ex; ++i) {
        const auto im = static_cast<std::size_t>(
            std::clamp(static_cast<std::ptrdiff_t>(i) - 1, std::ptrdiff_t{0}, last));
        const auto ic = static_cast<std::size_t>(
            std::clamp(static_cast<std::ptrdiff_t>(i), std::ptrdiff_t{0}, last));
        out[i] = 0.25 * (((row[0][im] + row[1][im]) + row[2][ic]) + row[3][ic]);
      }
    });
  }
#pragma omp barrier
  // eps mu du_e/dx_d on the edges, for both orderings (d, e) of each pair; zero on the edges at
  // the d boundaries, which no unknown of component d uses
  for (const auto& [p, q] : kPairs) {
    const Index3 dims = edge_dims(n, p, q);
    const double* ee = m.edge_eps[static_cast<std::size_t>(edge_pair(p, q))].data();
    const auto ex = static_cast<std::size_t>(dims[0]);
    for (const auto& pair_order : {std::pair{p, q}, std::pair{q, p}}) {
      const int d = pair_order.first, e = pair_order.second;  // (a lambda below captures d)
      const auto sd = static_cast<std::size_t>(d);
      const auto& fe = m.comp[static_cast<std::size_t>(e)];
      double* sh = m.shear[sd][static_cast<std::size_t>(e)].data();
      const double* ue = vel[static_cast<std::size_t>(e)];
      const auto skipped = [&](int a) {
        const int global = a + origin[sd];
        return a == 0 || a == n[sd] || global == 0 || global == whole[sd];
      };
      staggered::for_each_row_shared(dims, [&](int j, int k) {
        const Index3 row{0, j, k};
        if (d != 0 && skipped(row[sd])) return;
        const std::size_t g0 = staggered::linear(dims, row);
        const std::size_t hi0 = staggered::linear(fe.dims, row);  // e-face at d-cell a
        const std::size_t lo0 = hi0 - fe.stride[sd];
        for (std::size_t i = 0; i < ex; ++i) {
          if (d == 0 && skipped(static_cast<int>(i))) continue;
          sh[g0 + i] = ee[g0 + i] * mu * (ue[hi0 + i] - ue[lo0 + i]) / h[d];
        }
      });
    }
  }
}

void update_stress_terms(const GasFields& fields, const Vec3& h, double mu, MomentumSystem& m) {
  size_stress_terms(fields, m);
#pragma omp parallel
  fill_stress_terms(fields, h, mu, m);
}

}  // namespace rodbed::detail
