// PISO for the volume-averaged gas equations on the staggered grid (Issa 1986; Model A of
// Mahajan 2018, Eq. 18-19). The steps of one gas step:
//   1. assemble the momentum equation of every unknown face velocity: implicit time term,
//      upwind convection with the fluxes of the previous step, viscous Laplacian, drag K;
//   2. predictor: solve it with the old pressure (symmetric Gauss-Seidel);
//   3. pressure_corrections times: u = H(u)/a_P - (eps V / a_P) grad p with the continuity
//      equation including d(eps)/dt gives a Poisson equation with coefficient eps^2 V / a_P
//      per face (CFDEM's eps^2/A for Model A), solved by hypre; then correct u.
#include "rodbed/cfd/gas_solver.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/cfd/staggered_layout.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {

using staggered::Index3;

// Momentum equation of face f of one component:
//   ap[f] u_f = sum_dir a[dir][f] u_nb(dir) + b[f] - eps_f V (p_+ - p_-) / h
// Neighbour dir is -x, +x, -y, +y, -z, +z; a is zero where the neighbour lies outside the
// face lattice (boundary rules are folded into ap and b). Fixed faces have unknown[f] == 0.
struct GasSolver::Momentum {
  struct Component {
    Index3 dims{};
    std::vector<double> ap, b, eps;
    std::array<std::vector<double>, 6> a;
    std::vector<char> unknown;
  };
  std::array<Component, 3> comp;
  std::array<std::vector<double>, 3> flux;  // eps u A of the previous step on every face
};

namespace {

std::vector<double>& component(GasFields& f, int d) {
  return d == 0 ? f.u : (d == 1 ? f.v : f.w);
}
const std::vector<double>& component(const GasFields& f, int d) {
  return d == 0 ? f.u : (d == 1 ? f.v : f.w);
}

std::size_t ud(int d) {
  return static_cast<std::size_t>(d);
}

}  // namespace

GasSolver::GasSolver(const GasSettings& s)
    : settings_(s),
      fields_(Grid(s.cells, s.domain)),
      h_(fields_.grid.spacing()),
      pressure_solver_(s.cells, s.solver_tolerance, s.solver_max_iterations),
      momentum_(std::make_unique<Momentum>()) {
  if (s.pressure_corrections < 1) throw InputError("gas.pressure_corrections must be at least 1");
  const Index3 n = fields_.grid.n;
  for (int d = 0; d < 3; ++d) {
    auto& c = momentum_->comp[ud(d)];
    c.dims = staggered::face_dims(n, d);
    const std::size_t m = staggered::count(c.dims);
    c.ap.assign(m, 1.0);
    c.b.assign(m, 0.0);
    c.eps.assign(m, 1.0);
    for (auto& a : c.a) a.assign(m, 0.0);
    c.unknown.assign(m, 0);
    staggered::for_each(c.dims, [&](const Index3& f) {
      const int i = f[ud(d)];
      // Walls fix the normal velocity on x and y boundary faces, the inlet the bottom face;
      // the outlet face (z = Lz) carries an unknown velocity.
      const bool fixed = i == 0 || (d < 2 && i == n[ud(d)]);
      c.unknown[staggered::linear(c.dims, f)] = fixed ? 0 : 1;
    });
    momentum_->flux[ud(d)].assign(m, 0.0);
  }
  fields_.pressure.assign(fields_.grid.cells(), s.outlet_pressure);
}

GasSolver::~GasSolver() = default;

double GasSolver::face_voidage(int d, int i, int j, int k) const {
  const Index3 n = fields_.grid.n;
  const Index3 f{i, j, k};
  const int m = f[ud(d)];
  const auto eps = [&](const Index3& c) { return fields_.voidage[staggered::linear(n, c)]; };
  if (m == 0) return eps(f);
  if (m == n[ud(d)]) return eps(staggered::shifted(f, d, -1));
  return 0.5 * (eps(f) + eps(staggered::shifted(f, d, -1)));
}

double GasSolver::face_volume_flux(int d, int i, int j, int k) const {
  const Index3 f{i, j, k};
  const Vec3 h = h_;
  const double area = h[0] * h[1] * h[2] / h[d];
  if (d == 2 && k == 0) return settings_.inlet_velocity * area;
  const auto& vel = component(fields_, d);
  const double uf = vel[staggered::linear(staggered::face_dims(fields_.grid.n, d), f)];
  return face_voidage(d, i, j, k) * uf * area;
}

void GasSolver::initialise_hydrostatic() {
  const Index3 n = fields_.grid.n;
  std::fill(fields_.u.begin(), fields_.u.end(), 0.0);
  std::fill(fields_.v.begin(), fields_.v.end(), 0.0);
  const Index3 wd = staggered::face_dims(n, 2);
  staggered::for_each(wd, [&](const Index3& f) {
    fields_.w[staggered::linear(wd, f)] =
        settings_.inlet_velocity / face_voidage(2, f[0], f[1], f[2]);
  });
  const double gz = settings_.gravity_on ? settings_.gravity[2] : 0.0;
  staggered::for_each(n, [&](const Index3& c) {
    const double z = (c[2] + 0.5) * h_[2];
    // dp/dz = rho g_z with p = p_out at z = Lz
    fields_.pressure[staggered::linear(n, c)] =
        settings_.outlet_pressure + settings_.density * gz * (z - settings_.domain[2]);
  });
}

// Face-centred value of a cell quantity: arithmetic mean of the two cells (the adjacent cell
// on a boundary face), the rule face_voidage uses.
template <class Get>
static double face_mean(const Index3& n, int d, const Index3& f, Get get) {
  const int m = f[ud(d)];
  if (m == 0) return get(staggered::linear(n, f));
  const std::size_t lo = staggered::linear(n, staggered::shifted(f, d, -1));
  if (m == n[ud(d)]) return get(lo);
  return 0.5 * (get(lo) + get(staggered::linear(n, f)));
}

void GasSolver::assemble_momentum(double dt) {
  const Index3 n = fields_.grid.n;
  const double rho = settings_.density;
  const double mu = settings_.viscosity;
  const double vol = fields_.grid.cell_volume();
  const bool no_slip = settings_.wall_condition == WallCondition::no_slip;
  auto& flux = momentum_->flux;
  update_normal_stress();
  const auto eps_cell = [&](const Index3& c) {
    return fields_.voidage[staggered::linear(n, staggered::clamped(c, n))];
  };

  for (int d = 0; d < 3; ++d) {
    auto& c = momentum_->comp[ud(d)];
    const auto& vel = component(fields_, d);
    staggered::for_each(c.dims, [&](const Index3& f) {
      const std::size_t fi = staggered::linear(c.dims, f);
      const double eps_f = face_voidage(d, f[0], f[1], f[2]);
      c.eps[fi] = eps_f;
      for (auto& a : c.a) a[fi] = 0.0;
      if (!c.unknown[fi]) {
        c.ap[fi] = 1.0;
        c.b[fi] = vel[fi];
        return;
      }
      // time term (backward Euler), drag K (implicit), u_s K, explicit force, gravity
      const double k_f =
          face_mean(n, d, f, [&](std::size_t q) { return fields_.exchange_coefficient[q]; });
      const double us_f =
          face_mean(n, d, f, [&](std::size_t q) { return fields_.solids_velocity[q][d]; });
      const double src_f =
          face_mean(n, d, f, [&](std::size_t q) { return fields_.explicit_source[q][d]; });
      const double g = settings_.gravity_on ? settings_.gravity[d] : 0.0;
      double ap = rho * eps_f * vol / dt + k_f * vol;
      double b = rho * eps_f * vol / dt * vel[fi] + k_f * vol * us_f +
                 vol * (src_f + eps_f * rho * g) + vol * explicit_stress(d, f);

      for (int e = 0; e < 3; ++e) {
        const double he = h_[e];
        for (int s = -1; s <= 1; s += 2) {
          const std::size_t dir = static_cast<std::size_t>(2 * e + (s > 0 ? 1 : 0));
          double diff = 0;   // mu eps A / h of the control-volume face
          double mflux = 0;  // rho eps u A through it, positive along +e
          if (e == d) {
            const int cc = f[ud(d)] + (s > 0 ? 0 : -1);  // cell between the two faces
            if (cc >= n[ud(d)]) continue;                // above the outlet: zero gradient, outflow
            const Index3 cell = staggered::shifted(f, d, cc - f[ud(d)]);
            diff = mu * eps_cell(cell) * vol / (he * he);
            const Index3 lo = staggered::shifted(f, d, cc - f[ud(d)]);
            const Index3 hi = staggered::shifted(lo, d, 1);
            mflux = 0.5 * rho *
                    (flux[ud(d)][staggered::linear(c.dims, lo)] +
                     flux[ud(d)][staggered::linear(c.dims, hi)]);
          } else {
            const Index3 nb_cell = staggered::shifted(f, e, s);
            // eps on the edge: mean of the (up to) four cells around it
            const Index3 a0 = staggered::shifted(f, d, -1);
            const double eps_edge = 0.25 * (eps_cell(f) + eps_cell(a0) + eps_cell(nb_cell) +
                                            eps_cell(staggered::shifted(a0, e, s)));
            diff = mu * eps_edge * vol / (he * he);
            // flux through the edge: mean of the e-face fluxes of the cells on either side
            const Index3 edims = staggered::face_dims(n, e);
            Index3 ef = f;
            ef[ud(e)] += (s > 0 ? 1 : 0);
            double sum = 0;
            int cnt = 0;
            for (int side = -1; side <= 0; ++side) {
              const int m = f[ud(d)] + side;
              if (m < 0 || m >= n[ud(d)]) continue;
              sum += flux[ud(e)][staggered::linear(edims, staggered::shifted(ef, d, side))];
              ++cnt;
            }
            mflux = cnt > 0 ? rho * sum / cnt : 0.0;
            const int nb = nb_cell[ud(e)];
            if (nb < 0 || nb >= n[ud(e)]) {
              const bool inflow = s * mflux < 0;
              if (e < 2) {
                if (no_slip) ap += 2 * diff;  // u = 0 on the wall: ghost value -u
              } else if (s < 0) {
                ap += 2 * diff;  // inlet: no tangential gas velocity
                if (inflow) ap += std::abs(mflux);
              } else if (inflow) {
                ap += std::abs(mflux);  // outlet: inflow blocked, carries no momentum
              }
              continue;
            }
          }
          ap += diff;
          c.a[dir][fi] += diff;
          if (s * mflux < 0) {  // inflow through this face: upwind value of the neighbour
            ap += std::abs(mflux);
            c.a[dir][fi] += std::abs(mflux);
          }
        }
      }
      c.ap[fi] = ap;
      c.b[fi] = b;
    });
  }
}

// p_+ - p_- across face f of component d; the outlet face sees p_out at distance h/2.
double GasSolver::face_pressure_difference(int d, int i, int j, int k) const {
  const Index3 n = fields_.grid.n;
  const Index3 f{i, j, k};
  const double pm = fields_.pressure[staggered::linear(n, staggered::shifted(f, d, -1))];
  if (f[ud(d)] == n[ud(d)]) return 2.0 * (settings_.outlet_pressure - pm);
  return fields_.pressure[staggered::linear(n, f)] - pm;
}

void GasSolver::update_fluxes() {
  const Index3 n = fields_.grid.n;
  for (int d = 0; d < 3; ++d) {
    const Index3 dims = staggered::face_dims(n, d);
    staggered::for_each(dims, [&](const Index3& f) {
      momentum_->flux[ud(d)][staggered::linear(dims, f)] = face_volume_flux(d, f[0], f[1], f[2]);
    });
  }
}

namespace {

// sum_dir a[dir] u_nb of face fi; strides of the face lattice along x, y, z.
template <class C>
double neighbour_sum(const C& c, const std::vector<double>& u, std::size_t fi,
                     const std::array<std::size_t, 3>& stride) {
  double sum = 0;
  for (std::size_t e = 0; e < 3; ++e) {
    const double am = c.a[2 * e][fi];
    const double ap = c.a[2 * e + 1][fi];
    if (am != 0.0) sum += am * u[fi - stride[e]];
    if (ap != 0.0) sum += ap * u[fi + stride[e]];
  }
  return sum;
}

template <class C>
std::array<std::size_t, 3> strides(const C& c) {
  const auto nx = static_cast<std::size_t>(c.dims[0]);
  const auto ny = static_cast<std::size_t>(c.dims[1]);
  return {1, nx, nx * ny};
}

}  // namespace

void GasSolver::solve_predictor() {
  const double vol = fields_.grid.cell_volume();
  report_.momentum_sweeps = 0;
  report_.momentum_residual = 0;
  for (int d = 0; d < 3; ++d) {
    auto& c = momentum_->comp[ud(d)];
    auto& u = component(fields_, d);
    const auto stride = strides(c);
    // right-hand side with the old pressure
    std::vector<double> rhs(c.b.size(), 0.0);
    double rhs_norm = 0;
    staggered::for_each(c.dims, [&](const Index3& f) {
      const std::size_t fi = staggered::linear(c.dims, f);
      if (!c.unknown[fi]) return;
      rhs[fi] = c.b[fi] - c.eps[fi] * vol / h_[d] * face_pressure_difference(d, f[0], f[1], f[2]);
      rhs_norm += rhs[fi] * rhs[fi];
    });
    rhs_norm = std::sqrt(rhs_norm);
    const std::size_t m = c.b.size();
    const auto residual = [&]() {
      double r2 = 0;
      for (std::size_t fi = 0; fi < m; ++fi) {
        if (!c.unknown[fi]) continue;
        const double r = rhs[fi] + neighbour_sum(c, u, fi, stride) - c.ap[fi] * u[fi];
        r2 += r * r;
      }
      return rhs_norm > 0 ? std::sqrt(r2) / rhs_norm : std::sqrt(r2);
    };
    double rel = residual();
    int sweeps = 0;
    while (rel > settings_.momentum_tolerance && sweeps < settings_.momentum_max_sweeps) {
      for (std::size_t fi = 0; fi < m; ++fi)  // forward sweep
        if (c.unknown[fi]) u[fi] = (rhs[fi] + neighbour_sum(c, u, fi, stride)) / c.ap[fi];
      for (std::size_t fi = m; fi-- > 0;)  // backward sweep
        if (c.unknown[fi]) u[fi] = (rhs[fi] + neighbour_sum(c, u, fi, stride)) / c.ap[fi];
      sweeps += 2;
      rel = residual();
    }
    report_.momentum_sweeps = std::max(report_.momentum_sweeps, sweeps);
    report_.momentum_residual = std::max(report_.momentum_residual, rel);
  }
}

void GasSolver::correct_pressure(double dt) {
  const Index3 n = fields_.grid.n;
  const double vol = fields_.grid.cell_volume();
  const std::size_t cells = fields_.grid.cells();
  // u_f = hat_f - r_f (p_+ - p_-) / h with hat = (H(u) + b) / a_P and r = eps V / a_P
  std::array<std::vector<double>, 3> hat, r;
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    const auto& u = component(fields_, d);
    const auto stride = strides(c);
    hat[ud(d)].assign(c.b.size(), 0.0);
    r[ud(d)].assign(c.b.size(), 0.0);
    for (std::size_t fi = 0; fi < c.b.size(); ++fi) {
      if (!c.unknown[fi]) continue;
      hat[ud(d)][fi] = (c.b[fi] + neighbour_sum(c, u, fi, stride)) / c.ap[fi];
      r[ud(d)][fi] = c.eps[fi] * vol / c.ap[fi];
    }
  }
  // Continuity of cell c: sum of outward eps u A + V (eps - eps_old) / dt = 0.
  PressureSolver::System sys;
  sys.diag.assign(cells, 0.0);
  for (auto& o : sys.off) o.assign(cells, 0.0);
  sys.rhs.assign(cells, 0.0);
  staggered::for_each(n, [&](const Index3& cell) {
    const std::size_t ci = staggered::linear(n, cell);
    double diag = 0;
    double rhs = -vol * (fields_.voidage[ci] - fields_.voidage_old[ci]) / dt;
    for (int d = 0; d < 3; ++d) {
      const auto& c = momentum_->comp[ud(d)];
      const double area = vol / h_[d];
      for (int side = 0; side <= 1; ++side) {
        const Index3 f = staggered::shifted(cell, d, side);
        const std::size_t fi = staggered::linear(c.dims, f);
        const double sigma = side == 1 ? 1.0 : -1.0;  // outward
        if (!c.unknown[fi]) {
          rhs -= sigma * face_volume_flux(d, f[0], f[1], f[2]);
          continue;
        }
        const double eps_f = c.eps[fi];
        const double coef = eps_f * area * r[ud(d)][fi] / h_[d];
        rhs -= sigma * eps_f * area * hat[ud(d)][fi];
        if (side == 1 && f[ud(d)] == n[ud(d)]) {  // outlet: p_+ = 2 p_out - p_c
          diag += 2.0 * coef;
          rhs += 2.0 * coef * settings_.outlet_pressure;
          continue;
        }
        diag += coef;
        sys.off[ud(2 * d + side)][ci] = coef;
      }
    }
    sys.diag[ci] = diag;
    sys.rhs[ci] = rhs;
  });
  const PressureSolveResult res = pressure_solver_.solve(sys, fields_.pressure);
  report_.pressure_iterations = res.iterations;
  report_.pressure_residual = res.relative_residual;
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    auto& u = component(fields_, d);
    staggered::for_each(c.dims, [&](const Index3& f) {
      const std::size_t fi = staggered::linear(c.dims, f);
      if (!c.unknown[fi]) return;
      u[fi] = hat[ud(d)][fi] - r[ud(d)][fi] / h_[d] * face_pressure_difference(d, f[0], f[1], f[2]);
    });
  }
}

void GasSolver::step(double dt) {
  if (!(dt > 0)) throw RunError("gas step must be positive");
  const Index3 n = fields_.grid.n;
  // the inlet face velocity follows the current void fraction: eps u_z = U0
  const Index3 wd = staggered::face_dims(n, 2);
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
      fields_.w[staggered::linear(wd, {i, j, 0})] =
          settings_.inlet_velocity / face_voidage(2, i, j, 0);
  update_fluxes();
  assemble_momentum(dt);
  solve_predictor();
  for (int corr = 0; corr < settings_.pressure_corrections; ++corr) correct_pressure(dt);
  update_fluxes();
  update_report(dt);
}

void GasSolver::update_report(double dt) {
  const Index3 n = fields_.grid.n;
  const double vol = fields_.grid.cell_volume();
  double worst = 0;
  double scale = 0;
  double cfl = 0;
  bool finite = true;
  staggered::for_each(n, [&](const Index3& cell) {
    const std::size_t ci = staggered::linear(n, cell);
    const double storage = vol * (fields_.voidage[ci] - fields_.voidage_old[ci]) / dt;
    double net = storage;
    double throughput = std::abs(storage);
    double c = 0;
    for (int d = 0; d < 3; ++d) {
      const auto& flux = momentum_->flux[ud(d)];
      const Index3 dims = staggered::face_dims(n, d);
      const auto& u = component(fields_, d);
      const std::size_t lo = staggered::linear(dims, cell);
      const std::size_t hi = staggered::linear(dims, staggered::shifted(cell, d, 1));
      net += flux[hi] - flux[lo];
      throughput += std::abs(flux[hi]) + std::abs(flux[lo]);
      c += dt * std::max(std::abs(u[lo]), std::abs(u[hi])) / h_[d];
      if (!std::isfinite(u[lo]) || !std::isfinite(u[hi])) finite = false;
    }
    worst = std::max(worst, std::abs(net));
    scale = std::max(scale, throughput);
    cfl = std::max(cfl, c);
  });
  if (!finite) throw RunError("gas velocity is not finite after the gas step");
  report_.continuity_error = scale > 0 ? worst / scale : worst;
  report_.max_cfl = cfl;
}

}  // namespace rodbed
