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
  // layer use clamped neighbours, and only the faces of owned cells read them
  const Index3 n = fields.grid.stored_extent();
  const Index3 origin = fields.grid.stored.lo;
  const Index3 whole = fields.grid.n;
  const auto& eps = fields.voidage;
  const std::array<const std::vector<double>*, 3> vel{&fields.u, &fields.v, &fields.w};
  // cells: eps mu (du_d/dx_d - 2/3 div u)
  staggered::for_each_shared(n, [&](const Index3& c) {
    const std::size_t ci = staggered::linear(n, c);
    std::array<double, 3> du{};
    for (std::size_t q = 0; q < 3; ++q) {
      const auto& fs = m.comp[q];
      const std::size_t lo = staggered::linear(fs.dims, c);
      du[q] = ((*vel[q])[lo + fs.stride[q]] - (*vel[q])[lo]) / h[static_cast<int>(q)];
    }
    const double div = du[0] + du[1] + du[2];
    for (std::size_t q = 0; q < 3; ++q)
      m.normal_stress[q][ci] = eps[ci] * mu * (du[q] - 2.0 / 3.0 * div);
  });
  // edges of each pair: mean eps of the (up to) four cells around the edge
  for (const auto& pair_axes : kPairs) {
    const int p = pair_axes.first, q = pair_axes.second;  // (the lambda below captures them)
    const Index3 dims = edge_dims(n, p, q);
    auto& ee = m.edge_eps[static_cast<std::size_t>(edge_pair(p, q))];
    staggered::for_each_shared(dims, [&](const Index3& g) {
      double sum = 0;
      for (int a = -1; a <= 0; ++a)
        for (int b = -1; b <= 0; ++b) {
          Index3 c = staggered::shifted(staggered::shifted(g, p, a), q, b);
          sum += eps[staggered::linear(n, staggered::clamped(c, n))];
        }
      ee[staggered::linear(dims, g)] = 0.25 * sum;
    });
  }
#pragma omp barrier
  // eps mu du_e/dx_d on the edges, for both orderings (d, e) of each pair; zero on the edges at
  // the d boundaries, which no unknown of component d uses
  for (const auto& [p, q] : kPairs) {
    const Index3 dims = edge_dims(n, p, q);
    const auto& ee = m.edge_eps[static_cast<std::size_t>(edge_pair(p, q))];
    for (const auto& pair_order : {std::pair{p, q}, std::pair{q, p}}) {
      const int d = pair_order.first, e = pair_order.second;  // (a lambda below captures d)
      const auto& fe = m.comp[static_cast<std::size_t>(e)];
      auto& sh = m.shear[static_cast<std::size_t>(d)][static_cast<std::size_t>(e)];
      const auto& ue = *vel[static_cast<std::size_t>(e)];
      staggered::for_each_shared(dims, [&](const Index3& g) {
        const int a = g[static_cast<std::size_t>(d)];
        const int global = a + origin[static_cast<std::size_t>(d)];
        if (a == 0 || a == n[static_cast<std::size_t>(d)] || global == 0 ||
            global == whole[static_cast<std::size_t>(d)])
          return;
        const std::size_t hi = staggered::linear(fe.dims, g);  // e-face at d-cell a
        const std::size_t lo = hi - fe.stride[static_cast<std::size_t>(d)];
        const std::size_t gi = staggered::linear(dims, g);
        sh[gi] = ee[gi] * mu * (ue[hi] - ue[lo]) / h[d];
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
