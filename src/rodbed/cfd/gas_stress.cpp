// The explicit part of the viscous stress of the volume-averaged gas (Mahajan 2018, Eq. 19):
// div(eps tau) with tau = mu (grad u + grad u^T) - 2/3 mu (div u) I. The Laplacian
// div(eps mu grad u) is implicit in the momentum matrix; the transpose and dilatation terms
// are evaluated here from the current velocities. They vanish for uniform eps and
// divergence-free flow, and matter where eps varies.
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/cfd/staggered_layout.hpp"

namespace rodbed {

using staggered::Index3;

namespace {

const std::vector<double>& component_of(const GasFields& f, int d) {
  return d == 0 ? f.u : (d == 1 ? f.v : f.w);
}

// du_d/dx_d at the centre of cell c.
double normal_derivative(const GasFields& g, int d, const Index3& c, double h) {
  const Index3 dims = staggered::face_dims(g.grid.n, d);
  const auto& u = component_of(g, d);
  return (u[staggered::linear(dims, staggered::shifted(c, d, 1))] - u[staggered::linear(dims, c)]) /
         h;
}

}  // namespace

void GasSolver::update_normal_stress() {
  const Index3 n = fields_.grid.n;
  const double mu = settings_.viscosity;
  for (auto& t : normal_stress_) t.assign(fields_.grid.cells(), 0.0);
  staggered::for_each(n, [&](const Index3& c) {
    const std::size_t ci = staggered::linear(n, c);
    std::array<double, 3> du{};
    for (int q = 0; q < 3; ++q)
      du[static_cast<std::size_t>(q)] = normal_derivative(fields_, q, c, h_[q]);
    const double div = du[0] + du[1] + du[2];
    for (std::size_t q = 0; q < 3; ++q)
      normal_stress_[q][ci] = fields_.voidage[ci] * mu * (du[q] - 2.0 / 3.0 * div);
  });
}

double GasSolver::explicit_stress(int d, const std::array<int, 3>& f) const {
  const Index3 n = fields_.grid.n;
  const double mu = settings_.viscosity;
  const auto eps_cell = [&](const Index3& c) {
    return fields_.voidage[staggered::linear(n, staggered::clamped(c, n))];
  };
  const auto sd = static_cast<std::size_t>(d);
  double total = 0;
  for (int e = 0; e < 3; ++e) {
    const auto se = static_cast<std::size_t>(e);
    if (e == d) {
      // cell centres on either side of the face; the cell above the outlet is clamped to the
      // top cell (zero gradient)
      const Index3 lo = staggered::shifted(f, d, -1);
      const Index3 hi = staggered::clamped(f, n);
      total += (normal_stress_[sd][staggered::linear(n, hi)] -
                normal_stress_[sd][staggered::linear(n, lo)]) /
               h_[e];
      continue;
    }
    if (f[sd] >= n[sd]) continue;  // outlet: zero gradient across the top
    double t[2] = {0, 0};          // shear stress on the control-volume faces at -e and +e
    const Index3 edims = staggered::face_dims(n, e);
    const auto& ue = component_of(fields_, e);
    for (int side = 0; side <= 1; ++side) {
      Index3 ef = f;
      ef[se] += side;  // e-face on this side of the control volume
      const double dud = (ue[staggered::linear(edims, ef)] -
                          ue[staggered::linear(edims, staggered::shifted(ef, d, -1))]) /
                         h_[d];
      const Index3 c0 = staggered::shifted(ef, e, -1);
      const double eps_edge =
          0.25 * (eps_cell(ef) + eps_cell(c0) + eps_cell(staggered::shifted(ef, d, -1)) +
                  eps_cell(staggered::shifted(c0, d, -1)));
      t[side] = eps_edge * mu * dud;
    }
    total += (t[1] - t[0]) / h_[e];
  }
  return total;
}

}  // namespace rodbed
