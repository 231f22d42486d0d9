// PISO for the volume-averaged gas equations on the staggered grid (Issa 1986; Model A of
// Mahajan 2018, Eq. 18-19). The steps of one gas step:
//   1. assemble the momentum equation of every unknown face velocity: implicit time term,
//      upwind convection with the fluxes of the previous step, viscous Laplacian, drag K;
//   2. predictor: solve it with the old pressure (red-black Gauss-Seidel);
//   3. pressure_corrections times: u = H(u)/a_P - (eps V / a_P) grad p with the continuity
//      equation including d(eps)/dt gives a Poisson equation with coefficient eps^2 V / a_P
//      per face (CFDEM's eps^2/A for Model A), solved by hypre; then correct u.
// The first z face above the inlet has a control volume from the inlet plane to the centre of
// the second row (1.5 cells), so that the gas takes the whole exchange source of the bottom row;
// the pressure unknown of the bottom row is the inlet-plane pressure (docs/model.md section 4).
#include "rodbed/cfd/gas_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "rodbed/cfd/momentum_system.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/stopwatch.hpp"

namespace rodbed {

using detail::CvShare;
using detail::FaceSystem;
using staggered::Index3;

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

// sum_dir a[dir] u_nb of face fi.
inline double neighbour_sum(const FaceSystem& c, const std::vector<double>& u, std::size_t fi) {
  double sum = 0;
  for (std::size_t e = 0; e < 3; ++e) {
    const double am = c.a[2 * e][fi];
    const double ap = c.a[2 * e + 1][fi];
    // A zero coefficient (a boundary: the neighbour may not exist) adds 0 * u[fi], which
    // leaves the sum as it is; selecting the index rather than branching lets the loop run
    // without jumps.
    sum += am * u[am != 0.0 ? fi - c.stride[e] : fi];
    sum += ap * u[ap != 0.0 ? fi + c.stride[e] : fi];
  }
  return sum;
}

// Face value of a cell quantity: arithmetic mean of the two cells, the adjacent cell on a
// boundary face (the rule face_voidage uses).
template <class Get>
double face_mean(const FaceSystem& c, std::size_t fi, Get get) {
  const std::ptrdiff_t lo = c.cell_lo[fi];
  const std::ptrdiff_t hi = c.cell_hi[fi];
  if (lo < 0) return get(static_cast<std::size_t>(hi));
  if (hi < 0) return get(static_cast<std::size_t>(lo));
  return 0.5 * (get(static_cast<std::size_t>(lo)) + get(static_cast<std::size_t>(hi)));
}

}  // namespace

namespace detail {

CvShare equation_share(int d, int m, int n) {
  if (d == 2 && m == 1 && n > 1) return {1.0, 0.5};  // first z face: down to the inlet
  if (m == n) return {1.0, 0.0};  // outlet face: the top cell's value over its whole volume
  return {0.5, 0.5};
}

CvShare domain_share(int d, int m, int n) {
  if (d == 2 && m == 1 && n > 1) return {1.0, 0.5};
  if (d == 2 && m == 0 && n > 1) return {0.0, 0.0};  // inlet: the first face took it
  if (m == 0) return {0.0, 0.5};                     // wall (or a one-row inlet)
  if (m == n) return {0.5, 0.0};  // wall, or outlet: the half of its volume inside the box
  return {0.5, 0.5};
}

}  // namespace detail

GasSolver::GasSolver(const GasSettings& s)
    : GasSolver(s, Decomposition::whole(Vec3::Zero(), s.domain, s.cells, 0.0),
                Communicator::single(), 0) {}

namespace {

// The decomposition of a cut grid; one process (whatever the domain its decomposition states)
// holds the whole grid.
Decomposition checked(const Decomposition& d, const GasSettings& s, const Communicator& comm) {
  if (d.ranks() == 1 && comm.size() == 1)
    return Decomposition::whole(Vec3::Zero(), s.domain, s.cells, 0.0);
  if (d.grid_cells() != s.cells ||
      !((d.domain_hi() - d.domain_lo() - s.domain).norm() <= 1e-12 * s.domain.norm()))
    throw std::logic_error("GasSolver: the decomposition is of another grid than gas.cells");
  if (d.ranks() != comm.size() || d.rank() != comm.rank())
    throw std::logic_error("GasSolver: the decomposition's ranks are not the communicator's");
  return d;
}

}  // namespace

GasSolver::GasSolver(const GasSettings& s, const Decomposition& decomposition,
                     const Communicator& comm, int ghost_layers)
    : settings_(s), comm_(comm), ghost_layers_(std::max(1, ghost_layers)) {
  if (s.pressure_corrections < 1) throw InputError("gas.pressure_corrections must be at least 1");
  build(checked(decomposition, s, comm));
}

void GasSolver::recut(const Decomposition& decomposition) {
  const GasFields whole = gathered_fields();
  build(checked(decomposition, settings_, comm_));
  set_from_whole(whole);
}

// The fields, exchanges, face systems and pressure solver of this process's part of the grid.
void GasSolver::build(const Decomposition& decomposition) {
  const GasSettings& s = settings_;
  decomposition_ = decomposition;
  fields_ =
      GasFields(Grid(decomposition_, s.domain, decomposition_.ranks() > 1 ? ghost_layers_ : 0));
  h_ = fields_.grid.spacing();
  pressure_solver_ = std::make_unique<PressureSolver>(decomposition_, comm_, s.solver_tolerance,
                                                      s.solver_max_iterations, s.pressure_method);
  momentum_ = std::make_unique<detail::MomentumSystem>();
  const Grid& grid = fields_.grid;
  halo_.reset();
  if (!grid.whole()) halo_ = std::make_unique<GasHalo>(decomposition_, ghost_layers_, comm_);
  const Index3 n = grid.n;
  const Index3 cells_here = grid.stored_extent();
  origin_ = grid.stored.lo;
  for (int d = 0; d < 3; ++d) {
    auto& c = momentum_->comp[ud(d)];
    c.dims = staggered::face_dims(cells_here, d);
    c.stride = detail::strides(c.dims);
    const std::size_t m = staggered::count(c.dims);
    c.ap.assign(m, 1.0);
    c.b.assign(m, 0.0);
    c.eps.assign(m, 1.0);
    for (auto& a : c.a) a.assign(m, 0.0);
    c.unknown.assign(m, 0);
    c.owned.assign(m, 0);
    c.solved.assign(m, 0);
    c.cell_lo.assign(m, -1);
    c.cell_hi.assign(m, -1);
    staggered::for_each(c.dims, [&](const Index3& f) {
      const std::size_t fi = staggered::linear(c.dims, f);
      const Index3 g = global(f);
      const int i = g[ud(d)];
      // Walls fix the normal velocity on x and y boundary faces, the inlet the bottom face;
      // the outlet face (z = Lz) carries an unknown velocity.
      const bool fixed = i == 0 || (d < 2 && i == n[ud(d)]);
      c.unknown[fi] = fixed ? 0 : 1;
      // this process solves the unknown faces it owns: those below its cells, and the grid's
      // top face where its block reaches it (gas_halo.hpp)
      Index3 cell = g;
      cell[ud(d)] = std::min(i, n[ud(d)] - 1);
      c.owned[fi] = grid.owned.contains(cell[0], cell[1], cell[2]) ? 1 : 0;
      c.solved[fi] = !fixed && c.owned[fi] ? 1 : 0;
      // the cells on either side, where they are stored here
      if (i > 0 && f[ud(d)] > 0)
        c.cell_lo[fi] = static_cast<std::ptrdiff_t>(
            staggered::linear(cells_here, staggered::shifted(f, d, -1)));
      if (i < n[ud(d)] && f[ud(d)] < cells_here[ud(d)])
        c.cell_hi[fi] = static_cast<std::ptrdiff_t>(staggered::linear(cells_here, f));
    });
    momentum_->flux[ud(d)].assign(m, 0.0);
    hat_[ud(d)].assign(m, 0.0);
    r_[ud(d)].assign(m, 0.0);
  }
  const auto owned = static_cast<std::size_t>(grid.owned.count());
  pressure_system_.diag.assign(owned, 0.0);
  for (auto& o : pressure_system_.off) o.assign(owned, 0.0);
  pressure_system_.rhs.assign(owned, 0.0);
  fields_.pressure.assign(grid.cells(), s.outlet_pressure);
  owned_pressure_.assign(halo_ ? owned : 0, 0.0);
}

Index3 GasSolver::global(const Index3& local) const {
  return {local[0] + origin_[0], local[1] + origin_[1], local[2] + origin_[2]};
}

void GasSolver::refresh_faces(std::array<std::vector<double>*, 3> faces) const {
  if (!halo_) return;
  const std::array<HaloField, 3> f{HaloField{GasLattice::x_faces, *faces[0]},
                                   HaloField{GasLattice::y_faces, *faces[1]},
                                   HaloField{GasLattice::z_faces, *faces[2]}};
  halo_->refresh(f);
}

void GasSolver::refresh_velocity() {
  refresh_faces({&fields_.u, &fields_.v, &fields_.w});
}

GasSolver::~GasSolver() = default;

double GasSolver::face_voidage(int d, int i, int j, int k) const {
  const auto& c = momentum_->comp[ud(d)];
  return face_mean(c, staggered::linear(c.dims, {i - origin_[0], j - origin_[1], k - origin_[2]}),
                   [&](std::size_t q) { return fields_.voidage[q]; });
}

double GasSolver::face_volume_flux(int d, int i, int j, int k) const {
  const double area = h_[0] * h_[1] * h_[2] / h_[d];
  if (d == 2 && k == 0) return settings_.inlet_velocity * area;
  const auto& c = momentum_->comp[ud(d)];
  const std::size_t fi =
      staggered::linear(c.dims, {i - origin_[0], j - origin_[1], k - origin_[2]});
  return face_voidage(d, i, j, k) * component(fields_, d)[fi] * area;
}

void GasSolver::initialise_hydrostatic() {
  const Index3 n = fields_.grid.stored_extent();
  std::fill(fields_.u.begin(), fields_.u.end(), 0.0);
  std::fill(fields_.v.begin(), fields_.v.end(), 0.0);
  const auto& cw = momentum_->comp[2];
  staggered::for_each(cw.dims, [&](const Index3& f) {
    const std::size_t fi = staggered::linear(cw.dims, f);
    fields_.w[fi] = settings_.inlet_velocity /
                    face_mean(cw, fi, [&](std::size_t q) { return fields_.voidage[q]; });
  });
  const double gz = settings_.gravity_on ? settings_.gravity[2] : 0.0;
  staggered::for_each(n, [&](const Index3& c) {
    const double z = pressure_height(c[2] + origin_[2]);
    // dp/dz = rho g_z with p = p_out at z = Lz
    fields_.pressure[staggered::linear(n, c)] =
        settings_.outlet_pressure + settings_.density * gz * (z - settings_.domain[2]);
  });
  refresh_velocity();  // the outer ghost faces saw one of their cells only
  fields_.voidage_old = fields_.voidage;
}

void GasSolver::update_fluxes() {
  const double vol = fields_.grid.cell_volume();
  // The three components in one parallel region, each loop shared without a barrier after it
  // (they write apart): a region costs more than a loop of these few cells (solve_predictor).
#pragma omp parallel
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    const auto& u = component(fields_, d);
    auto& flux = momentum_->flux[ud(d)];
    const double area = vol / h_[d];
    const auto m = static_cast<long long>(flux.size());
    // the inlet's faces (the first plane of w faces): the flux imposed exactly
    const auto imposed = static_cast<long long>(d == 2 && origin_[2] == 0 ? c.stride[2] : 0);
#pragma omp for schedule(static) nowait
    for (long long ff = 0; ff < m; ++ff) {
      const auto fi = static_cast<std::size_t>(ff);
      flux[fi] =
          ff < imposed
              ? settings_.inlet_velocity * area
              : face_mean(c, fi, [&](std::size_t q) { return fields_.voidage[q]; }) * u[fi] * area;
    }
  }
  // the outer ghost faces saw one of their cells only; the owned faces read their neighbours'
  auto& flux = momentum_->flux;
  refresh_faces({&flux[0], &flux[1], &flux[2]});
}

void GasSolver::assemble_momentum(double dt) {
  const Index3 n = fields_.grid.n;  // the whole grid: boundaries are where global indices end
  const double rho = settings_.density;
  const double mu = settings_.viscosity;
  const double vol = fields_.grid.cell_volume();
  const bool no_slip = settings_.wall_condition == WallCondition::no_slip;
  auto& sys = *momentum_;
  const auto& eps = fields_.voidage;
  // The stress terms and the three components' equations in one parallel region: a barrier
  // between them (the equations read the stress terms), none between the components.
  detail::size_stress_terms(fields_, sys);
#pragma omp parallel
  {
    detail::fill_stress_terms(fields_, h_, mu, sys);
#pragma omp barrier
    for (int d = 0; d < 3; ++d) {
      auto& c = sys.comp[ud(d)];
      const auto& vel = component(fields_, d);
      const auto& flux_d = sys.flux[ud(d)];
      const double g = settings_.gravity_on ? settings_.gravity[d] : 0.0;
      // The faces row by row along x, the offsets of the edges and e-faces around them found
      // once per row (per face, that index arithmetic cost as much as the equation). Per face
      // the arithmetic is the equation's as written below, in the same order.
      staggered::for_each_row_shared(c.dims, [&](int j, int k) {
        const Index3 row_start{0, j, k};
        const Index3 gr = global(row_start);
        const std::size_t f0 = staggered::linear(c.dims, row_start);
        // per direction e != d and side: the offsets of the edge and of the e-face at d-cell m
        // for i = 0 (along x the edge index also moves with the side)
        struct Across {
          std::size_t edge = 0, face = 0;
        };
        std::array<std::array<Across, 2>, 3> across{};
        for (int e = 0; e < 3; ++e) {
          if (e == d) continue;
          const auto pair = static_cast<std::size_t>(detail::edge_pair(d, e));
          for (int side = 0; side <= 1; ++side) {
            Index3 edge = row_start;
            edge[ud(e)] += side;
            across[ud(e)][ud(side)] = {staggered::linear(sys.edge_dims[pair], edge),
                                       staggered::linear(sys.comp[ud(e)].dims, edge)};
          }
        }
        for (int i = 0; i < c.dims[0]; ++i) {
          const std::size_t fi = f0 + static_cast<std::size_t>(i);
          const double eps_f = face_mean(c, fi, [&](std::size_t q) { return eps[q]; });
          c.eps[fi] = eps_f;
          for (auto& a : c.a) a[fi] = 0.0;
          if (!c.solved[fi]) {  // fixed, or a ghost face its owner solves
            c.ap[fi] = 1.0;
            c.b[fi] = vel[fi];
            continue;
          }
          const Index3 fg{gr[0] + i, gr[1], gr[2]};
          const int m = fg[ud(d)];
          const bool outlet_face = m == n[ud(d)];
          const auto lo = static_cast<std::size_t>(c.cell_lo[fi]);
          // Control volume in cells and the shares of the two cells in it: the first z face
          // reaches down to the inlet (whole bottom row + half the second: 1.5 cells).
          const CvShare share = detail::equation_share(d, m, n[ud(d)]);
          const double cv = share.lo + share.hi;
          // time term (backward Euler), drag K (implicit) with K u_s, explicit force, gravity;
          // the exchange is the integral of the cells' values over the control volume
          double k_int = 0, kus_int = 0, src_int = 0;
          for (const auto& [q, w] :
               {std::pair{c.cell_lo[fi], share.lo}, std::pair{c.cell_hi[fi], share.hi}}) {
            if (q < 0 || w == 0.0) continue;
            const auto qc = static_cast<std::size_t>(q);
            const double kq = fields_.exchange_coefficient[qc];
            k_int += w * kq;
            kus_int += w * kq * fields_.solids_velocity[qc][d];
            src_int += w * fields_.explicit_source[qc][d];
          }
          double ap = rho * eps_f * vol * cv / dt + k_int * vol;
          const double b = rho * eps_f * vol * cv / dt * vel[fi] + kus_int * vol +
                           vol * (src_int + cv * eps_f * rho * g);
          // explicit stress: normal part between the two cell centres (top cell repeated above
          // the outlet, i.e. zero gradient there)
          const std::size_t hi_cell = outlet_face ? lo : static_cast<std::size_t>(c.cell_hi[fi]);
          double stress =
              (sys.normal_stress[ud(d)][hi_cell] - sys.normal_stress[ud(d)][lo]) / h_[d];

          // along d: the control-volume faces are the cell centres on either side
          {
            const double he2 = h_[d] * h_[d];
            const std::size_t sd = c.stride[ud(d)];
            // -d side: cell lo, between faces fi - sd and fi (the first z face: the inlet plane)
            {
              const double diff = mu * eps[lo] * vol / he2;
              const double mflux =
                  cv > 1.0 ? rho * flux_d[fi - sd] : 0.5 * rho * (flux_d[fi - sd] + flux_d[fi]);
              const double a = diff + (mflux > 0 ? mflux : 0.0);  // inflow from below: upwind
              ap += a;
              c.a[2 * ud(d)][fi] = a;
            }
            if (!outlet_face) {
              const std::size_t hi = static_cast<std::size_t>(c.cell_hi[fi]);
              const double diff = mu * eps[hi] * vol / he2;
              const double mflux = 0.5 * rho * (flux_d[fi] + flux_d[fi + sd]);
              const double a = diff + (mflux < 0 ? -mflux : 0.0);
              ap += a;
              c.a[2 * ud(d) + 1][fi] = a;
            } else if (flux_d[fi] < 0) {
              // above the outlet: zero gradient; gas coming back in brings no momentum (as an
              // inlet-outlet condition does), which damps backflow
              ap += -rho * flux_d[fi];
            }
          }
          // across: the control-volume faces lie on the grid edges of the pair (d, e)
          for (int e = 0; e < 3; ++e) {
            if (e == d) continue;
            const auto se = ud(e);
            const double he = h_[e];
            const auto pair = static_cast<std::size_t>(detail::edge_pair(d, e));
            const auto& fe = sys.comp[se];
            const auto& flux_e = sys.flux[se];
            const auto& shear = sys.shear[ud(d)][se];
            const auto& edge_eps = sys.edge_eps[pair];
            double shear_side[2] = {0, 0};
            for (int side = 0; side <= 1; ++side) {
              const int s = side == 0 ? -1 : 1;
              const std::size_t ei = across[se][ud(side)].edge + static_cast<std::size_t>(i);
              shear_side[side] = shear[ei];
              // side faces of the control volume are cv cells tall
              const double diff = cv * mu * edge_eps[ei] * vol / (he * he);
              // flux through the edge: the e-face fluxes of the cells on either side, weighted
              // by their part of the control volume's height
              const std::size_t ef_hi = across[se][ud(side)].face + static_cast<std::size_t>(i);
              const std::size_t ef_lo = ef_hi - fe.stride[ud(d)];  // d-cell m - 1
              const double mflux =
                  outlet_face ? rho * flux_e[ef_lo]
                              : rho * (share.lo * flux_e[ef_lo] + share.hi * flux_e[ef_hi]);
              const bool inflow = s * mflux < 0;
              const int nb = fg[se] + s;
              if (nb < 0 || nb >= n[se]) {  // boundary across e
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
              const double a = diff + (inflow ? std::abs(mflux) : 0.0);
              ap += a;
              c.a[2 * se + ud(side)][fi] = a;
            }
            if (!outlet_face) stress += cv * (shear_side[1] - shear_side[0]) / he;
          }
          c.ap[fi] = ap;
          c.b[fi] = b + vol * stress;
        }
      });
    }
  }
}

// p_+ - p_- across face f of component d; the outlet face sees p_out at distance h/2.
double GasSolver::face_pressure_difference(int d, int i, int j, int k) const {
  const auto& c = momentum_->comp[ud(d)];
  const std::size_t fi =
      staggered::linear(c.dims, {i - origin_[0], j - origin_[1], k - origin_[2]});
  const double pm = fields_.pressure[static_cast<std::size_t>(c.cell_lo[fi])];
  if (c.cell_hi[fi] < 0) return 2.0 * (settings_.outlet_pressure - pm);
  return fields_.pressure[static_cast<std::size_t>(c.cell_hi[fi])] - pm;
}

namespace {

// p_+ - p_- across unknown face fi.
inline double pressure_difference(const FaceSystem& c, std::size_t fi, const std::vector<double>& p,
                                  double p_out) {
  const double pm = p[static_cast<std::size_t>(c.cell_lo[fi])];
  if (c.cell_hi[fi] < 0) return 2.0 * (p_out - pm);
  return p[static_cast<std::size_t>(c.cell_hi[fi])] - pm;
}

}  // namespace

// Red-black Gauss-Seidel: the faces with i + j + k even, then the odd ones. A face's
// neighbours all have the other parity, so each half sweep updates independent unknowns and
// runs over threads; the norms are summed by lattice rows in row order. The result is the same
// on any number of threads, which a lexicographic sweep's is not (it depends on the order of
// the unknowns). On a cut grid the parity is that of the global indices and the ghost faces are
// refreshed after every half sweep, so each sweep gives the one-process values; only the norms,
// summed over the processes in rank order, may differ in their last bits, and with them (rarely)
// the number of sweeps.
void GasSolver::solve_predictor() {
  const double vol = fields_.grid.cell_volume();
  const double p_out = settings_.outlet_pressure;
  report_.momentum_sweeps = 0;
  report_.momentum_residual = 0;
  for (int d = 0; d < 3; ++d) {
    auto& c = momentum_->comp[ud(d)];
    auto& u = component(fields_, d);
    const int nx = c.dims[0];
    const int rows = c.dims[1] * c.dims[2];
    const auto row_start = [&](int r) {
      return static_cast<std::size_t>(r % c.dims[1]) * c.stride[1] +
             static_cast<std::size_t>(r / c.dims[1]) * c.stride[2];
    };
    auto& row_squares = row_sums_;
    row_squares.assign(2 * static_cast<std::size_t>(rows), 0.0);
    // The whole solve of the component is one parallel region: its loops are shared by `omp
    // for` (the static split of a parallel for), and what needs one thread (the sums of the rows'
    // squares in row order, MPI) runs on the main thread between barriers. A parallel region
    // per loop cost about 3 us more per loop on two threads than a barrier, with only 5-20 us of
    // work in each (4320 cells).
    // Sums over the unknowns of first(fi)^2 and second(fi)^2 into the rows' slots (SECOND is
    // evaluated after FIRST for each unknown); every thread calls it.
    const auto row_sums_of_squares = [&](const auto& first, const auto& second) {
#pragma omp for schedule(static)
      for (int r = 0; r < rows; ++r) {
        double squares_1 = 0, squares_2 = 0;
        const std::size_t f0 = row_start(r);
        for (std::size_t fi = f0; fi < f0 + static_cast<std::size_t>(nx); ++fi) {
          if (!c.solved[fi]) continue;
          const double v1 = first(fi);
          squares_1 += v1 * v1;
          const double v2 = second(fi);
          squares_2 += v2 * v2;
        }
        row_squares[2 * static_cast<std::size_t>(r)] = squares_1;
        row_squares[2 * static_cast<std::size_t>(r) + 1] = squares_2;
      }
    };
    // The rows' sums added in row order, over the processes (main thread only).
    const auto total_of_pairs = [&] {
      std::array<double, 2> total{0, 0};
      for (std::size_t q = 0; q < row_squares.size(); ++q) total[q % 2] += row_squares[q];
      if (halo_) total = {comm_.sum(total[0]), comm_.sum(total[1])};
      return total;
    };
    // The same for the unknowns of one parity of i + j + k (global indices).
    const int origin_parity = origin_[0] + origin_[1] + origin_[2];
    const auto first_of_parity = [&](int parity, int r) {
      return (parity + origin_parity + r % c.dims[1] + r / c.dims[1]) % 2;
    };
    const auto row_sum_of_squares = [&](const auto& value, int parity) {
#pragma omp for schedule(static)
      for (int r = 0; r < rows; ++r) {
        double squares = 0;
        const std::size_t f0 = row_start(r);
        for (int i = first_of_parity(parity, r); i < nx; i += 2) {
          const std::size_t fi = f0 + static_cast<std::size_t>(i);
          if (!c.solved[fi]) continue;
          const double v = value(fi);
          squares += v * v;
        }
        row_squares[static_cast<std::size_t>(r)] = squares;
      }
    };
    const auto total_of_rows = [&] {
      double total = 0;
      for (int r = 0; r < rows; ++r) total += row_squares[static_cast<std::size_t>(r)];
      return halo_ ? comm_.sum(total) : total;
    };
    // right-hand side with the old pressure (kept in hat_ as scratch), its norm and the first
    // residual in one pass
    auto& rhs = hat_[ud(d)];
    const auto residual_at = [&](std::size_t fi) {
      return rhs[fi] + neighbour_sum(c, u, fi) - c.ap[fi] * u[fi];
    };
    const auto relative = [](double r2, double rhs_norm) {
      return rhs_norm > 0 ? std::sqrt(r2) / rhs_norm : std::sqrt(r2);
    };
    const GasLattice lattice = static_cast<GasLattice>(d);
    double rhs_norm = 0, rel = 0;
    int sweeps = 0;
#pragma omp parallel
    {
      row_sums_of_squares(
          [&](std::size_t fi) {
            rhs[fi] = c.b[fi] -
                      c.eps[fi] * vol / h_[d] * pressure_difference(c, fi, fields_.pressure, p_out);
            return rhs[fi];
          },
          residual_at);
#pragma omp master
      {
        const std::array<double, 2> first_sums = total_of_pairs();
        rhs_norm = std::sqrt(first_sums[0]);
        rel = relative(first_sums[1], rhs_norm);
      }
#pragma omp barrier
      // rel and sweeps change on the main thread between barriers: every thread sees the same
      // values and takes the same number of turns.
      while (rel > settings_.momentum_tolerance && sweeps < settings_.momentum_max_sweeps) {
        // two sweeps, each of its two halves (one parity of unknowns) a loop over the rows
        for (int half = 0; half < 4; ++half) {
          const int parity = half % 2;
#pragma omp for schedule(static)
          for (int r = 0; r < rows; ++r) {
            const std::size_t f0 = row_start(r);
            for (int i = first_of_parity(parity, r); i < nx; i += 2) {
              const std::size_t fi = f0 + static_cast<std::size_t>(i);
              if (c.solved[fi]) u[fi] = (rhs[fi] + neighbour_sum(c, u, fi)) / c.ap[fi];
            }
          }
          if (halo_) {
#pragma omp master
            halo_->refresh(HaloField{lattice, u});
#pragma omp barrier
          }
        }
        // After a sweep's second half the unknowns of parity 1 solve their equations from their
        // parity-0 neighbours, which it left unchanged: their residuals are rounding (1e-16
        // relative), far below any tolerance, so only parity 0 is summed (half a pass).
        row_sum_of_squares(residual_at, 0);
#pragma omp master
        {
          sweeps += 2;
          rel = relative(total_of_rows(), rhs_norm);
        }
#pragma omp barrier
      }
    }
    report_.momentum_sweeps = std::max(report_.momentum_sweeps, sweeps);
    report_.momentum_residual = std::max(report_.momentum_residual, rel);
  }
}

void GasSolver::correct_pressure(double dt, bool new_matrix) {
  const Index3 n = fields_.grid.stored_extent();
  const double vol = fields_.grid.cell_volume();
  const double p_out = settings_.outlet_pressure;
  // u_f = hat_f - r_f (p_+ - p_-) / h with hat = (H(u) + b) / a_P and r = eps V / a_P; the
  // components in one region, their loops without a barrier between (see update_fluxes)
#pragma omp parallel
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    const auto& u = component(fields_, d);
    auto& hat = hat_[ud(d)];
    auto& r = r_[ud(d)];
    const auto m = static_cast<long long>(c.b.size());
#pragma omp for schedule(static) nowait
    for (long long ff = 0; ff < m; ++ff) {
      const auto fi = static_cast<std::size_t>(ff);
      if (!c.solved[fi]) continue;
      hat[fi] = (c.b[fi] + neighbour_sum(c, u, fi)) / c.ap[fi];
      if (new_matrix) r[fi] = c.eps[fi] * vol / c.ap[fi];  // a_P is the step's: r is too
    }
  }
  // the upper faces of the owned cells at a cut are the neighbour's
  refresh_faces({&hat_[0], &hat_[1], &hat_[2]});
  if (new_matrix) refresh_faces({&r_[0], &r_[1], &r_[2]});
  // Continuity of cell c: sum of outward eps u A + V (eps - eps_old) / dt = 0. The matrix
  // (eps^2 A V / (a_P h) per face) is the same for every corrector of a step.
  auto& sys = pressure_system_;
  const CellBlock& owned = fields_.grid.owned;
  const Index3 owned_n{owned.hi[0] - owned.lo[0], owned.hi[1] - owned.lo[1],
                       owned.hi[2] - owned.lo[2]};
  const Index3 to_stored{owned.lo[0] - origin_[0], owned.lo[1] - origin_[1],
                         owned.lo[2] - origin_[2]};
  // Row by row along x, the rows' offsets found once (see assemble_momentum).
  const auto owned_nx = static_cast<std::size_t>(owned_n[0]);
  const int owned_rows = owned_n[1] * owned_n[2];
#pragma omp parallel for schedule(static)
  for (int row = 0; row < owned_rows; ++row) {
    const Index3 owned_start{0, row % owned_n[1], row / owned_n[1]};
    const std::size_t c0 = staggered::linear(owned_n, owned_start);  // in the system
    const Index3 start{to_stored[0], owned_start[1] + to_stored[1], owned_start[2] + to_stored[2]};
    const std::size_t s0 = staggered::linear(n, start);  // stored
    std::array<std::size_t, 3> f0{};
    for (int d = 0; d < 3; ++d) f0[ud(d)] = staggered::linear(momentum_->comp[ud(d)].dims, start);
    for (std::size_t i = 0; i < owned_nx; ++i) {
      const std::size_t ci = c0 + i, si = s0 + i;
      double diag = 0;
      double rhs = -vol * (fields_.voidage[si] - fields_.voidage_old[si]) / dt;
      for (int d = 0; d < 3; ++d) {
        const auto& c = momentum_->comp[ud(d)];
        const double area = vol / h_[d];
        const std::size_t f_lo = f0[ud(d)] + i;
        for (int side = 0; side <= 1; ++side) {
          const std::size_t fi = side == 0 ? f_lo : f_lo + c.stride[ud(d)];
          const double sigma = side == 1 ? 1.0 : -1.0;  // outward
          if (!c.unknown[fi]) {
            rhs -= sigma * momentum_->flux[ud(d)][fi];  // walls: 0; inlet: U0 A
            continue;
          }
          const double eps_f = c.eps[fi];
          const double coef = eps_f * area * r_[ud(d)][fi] / h_[d];
          rhs -= sigma * eps_f * area * hat_[ud(d)][fi];
          if (c.cell_hi[fi] < 0) {  // outlet: p_+ = 2 p_out - p_c
            diag += 2.0 * coef;
            rhs += 2.0 * coef * p_out;
            sys.off[ud(2 * d + side)][ci] = 0.0;
            continue;
          }
          diag += coef;
          sys.off[ud(2 * d + side)][ci] = coef;
        }
      }
      sys.diag[ci] = diag;
      sys.rhs[ci] = rhs;
    }
  }
  if (new_matrix) pressure_solver_->set_matrix(sys);
  const PressureSolveResult res = solve_pressure(sys.rhs);
  report_.pressure_solves.push_back(res);
  report_.pressure_iterations = std::max(report_.pressure_iterations, res.iterations);
  report_.pressure_residual = std::max(report_.pressure_residual, res.relative_residual);
#pragma omp parallel
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    auto& u = component(fields_, d);
    const auto& hat = hat_[ud(d)];
    const auto& r = r_[ud(d)];
    const auto m = static_cast<long long>(c.b.size());
#pragma omp for schedule(static) nowait
    for (long long ff = 0; ff < m; ++ff) {
      const auto fi = static_cast<std::size_t>(ff);
      if (!c.solved[fi]) continue;
      u[fi] = hat[fi] - r[fi] / h_[d] * pressure_difference(c, fi, fields_.pressure, p_out);
    }
  }
  refresh_velocity();
}

// The solve over the owned cells; on a cut grid their pressures are copied out of the stored
// block and back, and the ghosts refreshed.
PressureSolveResult GasSolver::solve_pressure(const std::vector<double>& rhs) {
  if (!halo_) return pressure_solver_->solve(rhs, fields_.pressure);
  const Grid& g = fields_.grid;
  const CellBlock& o = g.owned;
  std::size_t q = 0;
  for (int k = o.lo[2]; k < o.hi[2]; ++k)
    for (int j = o.lo[1]; j < o.hi[1]; ++j)
      for (int i = o.lo[0]; i < o.hi[0]; ++i)
        owned_pressure_[q++] = fields_.pressure[g.index(i, j, k)];
  const PressureSolveResult res = pressure_solver_->solve(rhs, owned_pressure_);
  q = 0;
  for (int k = o.lo[2]; k < o.hi[2]; ++k)
    for (int j = o.lo[1]; j < o.hi[1]; ++j)
      for (int i = o.lo[0]; i < o.hi[0]; ++i)
        fields_.pressure[g.index(i, j, k)] = owned_pressure_[q++];
  halo_->refresh(HaloField{GasLattice::cells, fields_.pressure});
  return res;
}

// Every stored cell's void fraction (now and at the last step) and exchange coefficient.
void GasSolver::check_cells() const {
  for (std::size_t c = 0; c < fields_.voidage.size(); ++c) {
    const double e = fields_.voidage[c], e_old = fields_.voidage_old[c];
    const double k = fields_.exchange_coefficient[c];
    if (!(e > 0 && e <= 1 + 1e-12 && e_old > 0 && e_old <= 1 + 1e-12) || !(k >= 0) ||
        !std::isfinite(k)) {
      const Index3 cell = fields_.grid.stored_cell(c);
      throw RunError(
          fmt::format("gas step: cell ({}, {}, {}) has void fraction {} (previous {}) and "
                      "exchange coefficient {}; expected 0 < eps <= 1 and K >= 0",
                      cell[0], cell[1], cell[2], e, e_old, k));
    }
  }
}

void GasSolver::step(double dt) {
  Stopwatch clock;
  if (!(dt > 0)) throw RunError("gas step must be positive");
  // On a cut grid a bad cell of one process stops all of them here, together (the next
  // exchange would leave the others waiting).
  comm_.together([&] { check_cells(); });
  // the inlet face velocity follows the current void fraction: eps u_z = U0
  if (origin_[2] == 0) {
    const auto& cw = momentum_->comp[2];
    for (std::size_t fi = 0; fi < cw.stride[2]; ++fi)
      fields_.w[fi] = settings_.inlet_velocity /
                      face_mean(cw, fi, [&](std::size_t q) { return fields_.voidage[q]; });
  }
  // Reset in place: the vectors keep their capacity (no allocation in the step).
  report_.pressure_iterations = 0;
  report_.pressure_residual = 0;
  report_.pressure_solves.clear();
  report_.corrector_seconds.clear();
  update_fluxes();
  assemble_momentum(dt);
  solve_predictor();
  report_.momentum_seconds = clock.lap();
  for (int corr = 0; corr < settings_.pressure_corrections; ++corr) {
    correct_pressure(dt, corr == 0);
    report_.corrector_seconds.push_back(clock.lap());
  }
  update_fluxes();
  update_report(dt);
  account_exchange();
  report_.checks_seconds = clock.lap();
  fields_.voidage_old = fields_.voidage;  // the next step's d eps/dt starts from here
}

double GasSolver::pressure_height(int k) const {
  return k == 0 && fields_.grid.n[2] > 1 ? 0.0 : (k + 0.5) * h_[2];
}

void GasSolver::account_exchange() {
  // The exchange each face's momentum equation took, with the new velocity, over the part of
  // its control volume inside the box; the fixed wall faces' half cells are held by the walls.
  const Index3 n = fields_.grid.n;
  const double vol = fields_.grid.cell_volume();
  report_.exchange_force.setZero();
  report_.exchange_force_on_walls.setZero();
  // By lattice rows over threads, the rows' sums added in row order: the same on any number of
  // threads (a diagnostic: it changes no field). The three components in one parallel region,
  // their rows' slots one after another.
  auto& row_sums = row_sums_;
  std::array<std::size_t, 4> first_row{};
  for (int d = 0; d < 3; ++d) {
    const auto& dims = momentum_->comp[ud(d)].dims;
    first_row[ud(d) + 1] = first_row[ud(d)] + static_cast<std::size_t>(dims[1] * dims[2]);
  }
  row_sums.assign(2 * first_row[3], 0.0);
#pragma omp parallel
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[ud(d)];
    const auto& u = component(fields_, d);
    const int rows = c.dims[1] * c.dims[2];
    double* sums = row_sums.data() + 2 * first_row[ud(d)];
#pragma omp for schedule(static) nowait
    for (int r = 0; r < rows; ++r) {
      const int j = r % c.dims[1], k = r / c.dims[1];
      double in_box = 0, on_walls = 0;
      for (int i = 0; i < c.dims[0]; ++i) {
        const Index3 f{i, j, k};
        const std::size_t fi = staggered::linear(c.dims, f);
        if (!c.owned[fi]) continue;
        const CvShare share = detail::domain_share(d, f[ud(d)] + origin_[ud(d)], n[ud(d)]);
        double force = 0;
        for (const auto& [q, w] :
             {std::pair{c.cell_lo[fi], share.lo}, std::pair{c.cell_hi[fi], share.hi}}) {
          if (q < 0 || w == 0.0) continue;
          const auto qc = static_cast<std::size_t>(q);
          force += w * vol *
                   (-fields_.exchange_coefficient[qc] * (u[fi] - fields_.solids_velocity[qc][d]) +
                    fields_.explicit_source[qc][d]);
        }
        (c.unknown[fi] ? in_box : on_walls) += force;
      }
      sums[2 * static_cast<std::size_t>(r)] = in_box;
      sums[2 * static_cast<std::size_t>(r) + 1] = on_walls;
    }
  }
  for (int d = 0; d < 3; ++d)
    for (std::size_t q = 2 * first_row[ud(d)]; q < 2 * first_row[ud(d) + 1]; q += 2) {
      report_.exchange_force[d] += row_sums[q];
      report_.exchange_force_on_walls[d] += row_sums[q + 1];
    }
  if (halo_) {
    report_.exchange_force = comm_.sum(report_.exchange_force);
    report_.exchange_force_on_walls = comm_.sum(report_.exchange_force_on_walls);
  }
}

void GasSolver::update_report(double dt) {
  const Index3 n = fields_.grid.stored_extent();
  const CellBlock& owned = fields_.grid.owned;
  const Index3 on{owned.hi[0] - owned.lo[0], owned.hi[1] - owned.lo[1], owned.hi[2] - owned.lo[2]};
  const double vol = fields_.grid.cell_volume();
  double worst = 0;
  double scale = 0;
  double cfl = 0;
  int not_finite = 0;
  const int rows = on[1] * on[2];
  // maxima (and a count) only: the same in any order, so for any thread count
#pragma omp parallel for schedule(static) reduction(max : worst, scale, cfl) reduction(+ : not_finite)
  for (int row = 0; row < rows; ++row) {
    for (int i = 0; i < on[0]; ++i) {
      const Index3 cell{i + owned.lo[0] - origin_[0], row % on[1] + owned.lo[1] - origin_[1],
                        row / on[1] + owned.lo[2] - origin_[2]};
      const std::size_t ci = staggered::linear(n, cell);
      const double storage = vol * (fields_.voidage[ci] - fields_.voidage_old[ci]) / dt;
      double net = storage;
      double throughput = std::abs(storage);
      double courant = 0;
      for (int d = 0; d < 3; ++d) {
        const auto& c = momentum_->comp[ud(d)];
        const auto& flux = momentum_->flux[ud(d)];
        const auto& u = component(fields_, d);
        const std::size_t lo = staggered::linear(c.dims, cell);
        const std::size_t hi = lo + c.stride[ud(d)];
        net += flux[hi] - flux[lo];
        throughput += std::abs(flux[hi]) + std::abs(flux[lo]);
        courant += dt * std::max(std::abs(u[lo]), std::abs(u[hi])) / h_[d];
        if (!std::isfinite(u[lo]) || !std::isfinite(u[hi])) ++not_finite;
      }
      worst = std::max(worst, std::abs(net));
      scale = std::max(scale, throughput);
      cfl = std::max(cfl, courant);
    }
  }
  if (halo_) {
    std::array<double, 4> m{worst, scale, cfl, static_cast<double>(not_finite)};
    comm_.max_in_place(m);
    worst = m[0], scale = m[1], cfl = m[2], not_finite = static_cast<int>(m[3]);
  }
  if (not_finite > 0) throw RunError("gas velocity is not finite after the gas step");
  report_.continuity_error = scale > 0 ? worst / scale : worst;
  report_.max_cfl = cfl;
  report_.cfl_exceeded = cfl > settings_.max_cfl;
}

}  // namespace rodbed
