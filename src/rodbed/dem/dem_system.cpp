#include "rodbed/dem/dem_system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <omp.h>

#include "rodbed/core/error.hpp"
#include "rodbed/dem/contact_law.hpp"
#include "rodbed/dem/dem_cost.hpp"
#include "rodbed/dem/kick_drift.hpp"
#include "rodbed/dem/pair_classify.hpp"
#include "rodbed/dem/pair_contacts.hpp"
#include "rodbed/dem/permute.hpp"
#include "rodbed/dem/rigid_body.hpp"
#include "rodbed/dem/rod_distribution.hpp"
#include "rodbed/dem/rod_pack.hpp"
#include "rodbed/dem/thread_chunks.hpp"
#include "rodbed/dem/wall_contacts.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

namespace {

void require_finite_positions(const ParticleStore& ps) {
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (!ps.position[i].allFinite())
      throw RunError(fmt::format("neighbour list: rod {} has a non-finite position", ps.id[i]));
}

Vec3 principal_moments(const RodShape& s) {
  return {s.transverse_inertia, s.axial_inertia, s.transverse_inertia};  // body axis = y
}

}  // namespace

DemSystem::DemSystem(const DemSettings& s)
    : rebalance_above_(s.rebalance_above), walls_(s.walls), gravity_(s.gravity), skin_(s.skin) {
  ps_.shapes = s.shapes;
  params_ = make_contact_params(s.contact, ps_.shapes);
  set_threads(s.threads);
}

void DemSystem::set_contact(const ContactSpec& spec) {
  params_ = make_contact_params(spec, ps_.shapes);
}

void DemSystem::set_threads(int n) {
  threads_ = n > 0 ? n : omp_get_max_threads();
  thread_force_.resize(static_cast<std::size_t>(threads_));
  thread_torque_.resize(static_cast<std::size_t>(threads_));
  thread_stats_.resize(static_cast<std::size_t>(threads_));
  thread_pairs_.resize(static_cast<std::size_t>(threads_));
  thread_written_.resize(static_cast<std::size_t>(threads_));
}

void DemSystem::rebuild_neighbours() {
  const auto carry = list_.records();
  if (distributed_) {
    rebuild_distributed(carry, nullptr);
    return;
  }
  list_.build(ps_, walls_, skin_, threads_, carry);
}

// Rods added or removed since the build (a rebuild after moving rods is the caller's call, see
// rebuild_neighbours(); within step() the displacement test below takes care of it).
void DemSystem::ensure_list() {
  if (distributed_) {
    if (needs_distributed_build_ || !list_.built_for(ps_))
      rebuild_distributed(list_.records(), nullptr);
    return;
  }
  if (list_.built_for(ps_)) return;
  rebuild_neighbours();
  store_rods_in_slot_order();
}

// The slots follow the cell grid; with the rods stored in a different order (the order they
// were poured in, or any order once a bed has mixed) the per-rod passes (kick-drift, force
// reduction, second kick, the next build) scatter over the whole store, which stops fitting in
// cache as the bed grows. Stored in slot order, every pass walks memory in the order of space.
// The order depends only on the positions at the build and the IDs (NeighbourList::build), so a
// store in that order stays as it is, and runs with and without reordering build the same lists.
void DemSystem::store_rods_in_slot_order() {
  const std::size_t n = ps_.size();
  if (!spatial_order_ || ps_.n_owned != n || is_identity(list_.order)) return;
  ps_.permute(list_.order);
  // The step's half-step velocities and momenta, if this is the rebuild inside a step.
  if (v_half_.size() == n) permute_by_gather(v_half_, list_.order);
  if (l_half_.size() == n) permute_by_gather(l_half_, list_.order);
  list_.renumber_rods_to_slots();
  ++reorders_;
}

double DemSystem::ghost_width() const {
  double longest = 0;
  for (const auto& sh : ps_.shapes) longest = std::max(longest, sh.total_length());
  return longest + skin_;
}

// Every process holds the same rods (a loaded state) or none: each keeps those of its block,
// placed by their positions at the last build when the list has one, so that the cut, the
// ghosts and the list are those the reference describes.
void DemSystem::distribute(const Decomposition& d, const Communicator& comm) {
  if (comm.size() == 1) return;
  const bool listed = list_.built_for(ps_);
  std::vector<ContactRecord> records = list_.records();
  NeighbourReference ref = neighbour_reference();
  const bool have_ref = listed && ref.position.size() == ps_.size();
  comm_ = comm;
  halo_ = Halo(d, comm);
  distributed_ = true;
  ps_.truncate(ps_.n_owned);
  std::vector<std::uint32_t> mine;
  std::vector<std::int64_t> kept_ids;
  for (std::size_t i = 0; i < ps_.size(); ++i)
    if (d.owner_of(have_ref ? ref.position[i] : ps_.position[i]) == comm.rank()) {
      mine.push_back(static_cast<std::uint32_t>(i));
      kept_ids.push_back(ps_.id[i]);
    }
  ps_.permute(mine);  // gathers the kept rods to the front
  ps_.truncate(mine.size());
  ps_.n_owned = mine.size();
  if (have_ref) {
    permute_by_gather(ref.position, mine);
    permute_by_gather(ref.axis, mine);
    ref.position.resize(mine.size());
    ref.axis.resize(mine.size());
  }
  std::sort(kept_ids.begin(), kept_ids.end());
  std::erase_if(records, [&](const ContactRecord& r) {
    return !std::binary_search(kept_ids.begin(), kept_ids.end(), r.id_i);
  });
  v_half_.clear();
  l_half_.clear();
  rebuild_distributed(records, have_ref ? &ref : nullptr);
  // The saved run's thread split, when it had this many processes and threads.
  const auto per_rank = static_cast<std::size_t>(threads_) + 1;
  if (restored_ranks_ == comm.size() &&
      restored_chunks_.size() == per_rank * static_cast<std::size_t>(comm.size())) {
    const auto first =
        restored_chunks_.begin() +
        static_cast<std::ptrdiff_t>(per_rank * static_cast<std::size_t>(comm.rank()));
    force_chunks_.assign(first, first + static_cast<std::ptrdiff_t>(per_rank));
    force_chunks_build_ = list_.builds();
  }
}

// The DEM's cost weights (dem/dem_cost.hpp: a rod 1, a contact 0.75, multiples of 1/8, so the
// sums over processes are exact in any order); the cut is a bisection of the grid's cell costs
// (parallel/decomposition.hpp), the same on every process.
void DemSystem::recut_if_unbalanced() {
  const double w_rod = cost_weights_.rod, w_contact = cost_weights_.contact;
  const double w_cell = cost_weights_.cell;
  const double mine = w_rod * static_cast<double>(ps_.n_owned) +
                      w_contact * static_cast<double>(last_.contacts_particle) +
                      w_cell * static_cast<double>(halo_.decomposition().owned_cells().count());
  const double mean = comm_.sum(mine) / comm_.size();
  imbalance_ = mean > 0 ? comm_.max(mine) / mean : 1.0;
  if (imbalance_ <= rebalance_above_) return;
  const Decomposition& d = halo_.decomposition();
  const CellGrid& grid = d.cell_grid();
  const std::array<int, 3>& n = grid.cells;
  const Vec3 lo = grid.lo, hi = grid.hi;
  std::vector<double> cost(grid.cell_count(), 0.0);
  for (std::size_t i = 0; i < ps_.n_owned; ++i) cost[grid.nearest_cell(ps_.position[i])] += w_rod;
  // Each touching pair of the list (listed once, by the owner of its smaller-ID rod), half in
  // each of its rods' cells.
  for (std::size_t a = 0; a < ps_.size(); ++a)
    for (std::uint32_t k = list_.begin[a]; k < list_.begin[a + 1]; ++k) {
      if (!list_.touching[k]) continue;
      cost[grid.nearest_cell(ps_.position[list_.order[a]])] += 0.5 * w_contact;
      cost[grid.nearest_cell(ps_.position[list_.order[list_.partner[k]]])] += 0.5 * w_contact;
    }
  comm_.sum_in_place(cost);
  for (double& c : cost) c += w_cell;  // once, after the sum over the processes
  Decomposition fresh = Decomposition::bisection(lo, hi, n, d.ghost_width(), comm_.size(),
                                                 comm_.rank(), cost, cost_weights_.columns_first);
  // Where whole cells cannot balance better (a bed filling few cells), the present cut stays:
  // a re-cut must lower the imbalance both cuts give this cost by more than 1 %.
  if (Decomposition::imbalance(fresh.block_costs(cost)) >=
      0.99 * Decomposition::imbalance(d.block_costs(cost)))
    return;
  halo_ = Halo(fresh, comm_);
  ++recuts_;
}

void DemSystem::rebuild_distributed(const std::vector<ContactRecord>& records,
                                    const NeighbourReference* ref) {
  const Decomposition& d = halo_.decomposition();
  std::vector<ContactRecord> carry = records;
  ps_.truncate(ps_.n_owned);
  v_half_.resize(ps_.n_owned);
  l_half_.resize(ps_.n_owned);
  std::vector<Vec3> now_position, now_axis;
  if (ref != nullptr) {
    // Placed by the reference already (distribute); listed from it, then moved to now.
    now_position = ps_.position;
    now_axis = ps_.axis;
    ps_.position = ref->position;
    ps_.axis = ref->axis;
  } else {
    // A rod gone non-finite has no block to move to; its process alone would find it, so all
    // stop here together (the run's guards then name the rod and keep the last good state).
    comm_.together([&] { require_finite_positions(ps_); });
    migrate_rods(ps_, {&v_half_, &l_half_}, carry, d, comm_);
  }
  RodGhostPlan plan = exchange_ghosts(ps_, d, comm_);
  comm_.together([&] { list_.build(ps_, walls_, skin_, threads_, carry); });
  halo_.set_rod_plan(std::move(plan));
  if (ref != nullptr) {
    std::copy(now_position.begin(), now_position.end(), ps_.position.begin());
    std::copy(now_axis.begin(), now_axis.end(), ps_.axis.begin());
    refresh_ghosts(ps_, halo_.rod_plan(), comm_);
  }
  store_owned_rods_in_slot_order();
  needs_distributed_build_ = false;
}

// The owned rods in the order of their slots (ghosts stay behind them, as they came), for the
// cache as in one process (store_rods_in_slot_order); the order follows from the positions at
// the build and the IDs only, so a restart puts the rods where the saved run had them.
void DemSystem::store_owned_rods_in_slot_order() {
  if (!spatial_order_) return;
  const std::size_t n = ps_.size(), no = ps_.n_owned;
  std::vector<std::uint32_t> gather;
  gather.reserve(n);
  for (std::size_t a = 0; a < n; ++a)
    if (list_.order[a] < no) gather.push_back(list_.order[a]);
  for (std::size_t i = no; i < n; ++i) gather.push_back(static_cast<std::uint32_t>(i));
  if (is_identity(gather)) return;
  ps_.permute(gather);
  const std::vector<std::uint32_t> owned(gather.begin(),
                                         gather.begin() + static_cast<std::ptrdiff_t>(no));
  if (v_half_.size() == no) permute_by_gather(v_half_, owned);
  if (l_half_.size() == no) permute_by_gather(l_half_, owned);
  list_.renumber_rods(gather);
  std::vector<std::uint32_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) new_index[gather[k]] = static_cast<std::uint32_t>(k);
  RodGhostPlan plan = halo_.rod_plan();
  for (auto& sent : plan.sent)
    for (auto& i : sent) i = new_index[i];
  halo_.set_rod_plan(std::move(plan));
  ++reorders_;
}

void DemSystem::gather(ParticleStore& rods, NeighbourReference& ref,
                       std::vector<ContactRecord>& records, std::vector<int>* per_rod) const {
  if (!distributed_) {
    rods = ps_;
    ref = neighbour_reference();
    records = export_contacts();
    return;
  }
  const LocalBed mine{ps_, neighbour_reference(), export_contacts(), threads_};
  GatheredBed all = gather_bed(mine, comm_, halo_.decomposition(), per_rod);
  rods = std::move(all.rods);
  ref = std::move(all.ref);
  records = std::move(all.records);
}

void DemSystem::import_contacts(const std::vector<ContactRecord>& records) {
  list_.build(ps_, walls_, skin_, threads_, records);
}

std::vector<ContactRecord> DemSystem::export_contacts() const {
  return list_.records();
}

NeighbourReference DemSystem::neighbour_reference() const {
  NeighbourReference ref;
  if (!list_.built_for(ps_)) return ref;
  ref.position = list_.positions_at_build();
  ref.axis = list_.axes_at_build();
  if (force_chunks_build_ == list_.builds())
    ref.force_chunks.assign(force_chunks_.begin(), force_chunks_.end());
  return ref;
}

void DemSystem::restore_neighbours(const std::vector<ContactRecord>& records,
                                   const NeighbourReference& ref) {
  restored_chunks_ = ref.force_chunks;
  restored_ranks_ = ref.ranks;
  if (ref.position.size() != ps_.size() || ref.axis.size() != ps_.size()) {
    list_.build(ps_, walls_, skin_, threads_, records);
    return;
  }
  ParticleStore at_build = ps_;
  at_build.position = ref.position;
  at_build.axis = ref.axis;
  list_.build(at_build, walls_, skin_, threads_, records);
  // The thread split was chosen from the contacts at that build, not today's: keep it (it
  // decides how the force sums are grouped). For another thread count it is chosen afresh.
  if (ref.ranks == 1 && ref.force_chunks.size() == static_cast<std::size_t>(threads_) + 1) {
    force_chunks_.assign(ref.force_chunks.begin(), ref.force_chunks.end());
    force_chunks_build_ = list_.builds();
  }
}

std::pair<double, double> DemSystem::fill_scratch(std::size_t first) {
  const std::size_t n = ps_.size();
  geom_.resize(n);
  motion_.resize(n);
  slot_shape_.resize(n);
  double v2 = 0, w2 = 0;
  for (std::size_t i = first; i < n; ++i)
    store_scratch(i, ps_.position[i], ps_.axis[i], ps_.velocity[i], ps_.omega[i], v2, w2);
  return {v2, w2};
}

void DemSystem::update_shape_constants() {
  shape_constants_.resize(ps_.shapes.size());
  for (std::size_t k = 0; k < ps_.shapes.size(); ++k) {
    const RodShape& s = ps_.shapes[k];
    shape_constants_[k] = {
        1.0 / s.mass,          s.transverse_inertia, s.axial_inertia, 1.0 / s.transverse_inertia,
        1.0 / s.axial_inertia, s.half_shaft(),       s.radius,        s.half_shaft() + s.radius};
  }
}

void DemSystem::update_force_chunks() {
  const auto nt = static_cast<std::size_t>(threads_);
  if (force_chunks_.size() == nt + 1 && force_chunks_build_ == list_.builds()) return;
  const std::size_t n = list_.begin.empty() ? 0 : list_.begin.size() - 1;
  // Work up to slot s, in units of about 25 instructions (callgrind): a rod's own share (walls,
  // clearing, summing) 1, a listed pair (classifying) 2, a touching pair (contact law) 9.
  std::vector<std::size_t> work(n + 1, 0);
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t w = 1;
    for (std::uint32_t k = list_.begin[s]; k < list_.begin[s + 1]; ++k)
      w += 2 + 9 * std::size_t{list_.touching[k]};
    work[s + 1] = work[s] + w;
  }
  force_chunks_.assign(nt + 1, n);
  force_chunks_[0] = 0;
  for (std::size_t t = 1; t < nt; ++t)
    force_chunks_[t] = static_cast<std::size_t>(
        std::lower_bound(work.begin(), work.end(), work[n] * t / nt) - work.begin());
  force_chunks_build_ = list_.builds();
}

// Pass 1 over the pairs [kb, ke): closest points and a kind per pair (pair_classify.hpp, four
// pairs at a time with AVX2). The kinds go to index lists by branch-free appends, so no branch
// depends on whether a pair touches (the predictor misses such branches about every other pair).
// With UpdateHistory the touching flags are updated and the springs of pairs that just
// separated reset.
template <bool UpdateHistory>
void DemSystem::classify_block(int t, std::uint32_t k0, std::uint32_t kb, std::uint32_t ke,
                               double near, PairCounts& n) {
  PairWork& work = thread_pairs_[static_cast<std::size_t>(t)];
  classify_pairs(reinterpret_cast<const double*>(geom_.data()), list_.owner.data() + kb,
                 list_.partner.data() + kb, ke - kb, near, work.t_i.data() + (kb - k0),
                 work.t_j.data() + (kb - k0), work.kind.data() + (kb - k0));
  std::size_t n_sep = 0;
  for (std::uint32_t k = kb; k < ke; ++k) {
    // Counts from bits, not comparisons, which the compiler may turn into branches.
    const unsigned kind = work.kind[k - k0];
    const unsigned touch = kind >> 1;  // kPairTouching = 2, kPairNear = 1
    work.touching[n.touching] = k;
    n.touching += touch;
    work.near[n.near] = k;
    n.near += kind & 1u;
    if constexpr (UpdateHistory) {
      // A spring is zero whenever its flag is, so only pairs that just separated need a reset.
      work.separated[n_sep] = k;
      n_sep += (touch ^ 1u) & list_.touching[k];
      list_.touching[k] = static_cast<std::uint8_t>(touch);
    }
  }
  if constexpr (UpdateHistory)
    for (std::size_t m = 0; m < n_sep; ++m) list_.history[work.separated[m]].setZero();
}

void DemSystem::set_pair_block(std::uint32_t pairs) {
  if (pairs == 0 || pairs % 4 != 0)
    throw std::invalid_argument(fmt::format(
        "DemSystem::set_pair_block: {} pairs; expected a positive multiple of 4", pairs));
  pair_block_ = pairs;
}

// The forces of the chunk's near pairs [from, to) (its near list), appended to its list of near
// forces after the KEPT already there; returns how many were added.
std::size_t DemSystem::near_forces_of(PairWork& work, std::size_t from, std::size_t to,
                                      std::size_t kept, const PairBatch& pairs) {
  if (work.near_forces.size() < kept + (to - from))
    work.near_forces.resize(2 * (kept + (to - from)));
  return near_pair_forces(pairs, work.near.data() + from, to - from,
                          work.near_forces.data() + kept);
}

// The rod-rod forces of thread t's pairs [k0, k1), block by block, so that the rods' records a
// block's pairs read stay in cache from the classifying pass through the force passes (on a bed
// past the caches each pass over the whole chunk fetched them from memory again). The sums come
// out as from whole passes, touching pairs in order (grouped in fours as over the whole list),
// then near pairs in order (grouped in fours likewise): block sizes are multiples of 4, so the
// classifying pass also groups its pairs as before.
template <bool UpdateHistory>
DemSystem::PairCounts DemSystem::pair_forces_chunk(int t, std::uint32_t k0, std::uint32_t k1,
                                                   double dt, double near, ForceSums& sums) {
  PairWork& work = thread_pairs_[static_cast<std::size_t>(t)];
  const std::size_t np = k1 - k0;
  work.t_i.resize(np);
  work.t_j.resize(np);
  work.touching.resize(np);
  work.near.resize(np);
  work.separated.resize(std::min<std::size_t>(np, pair_block_));
  work.kind.resize(np);
  const PairBatch pairs = pair_batch(t, k0, dt);
  PairCounts n;
  std::size_t touching_done = 0, near_done = 0, near_kept = 0;
  for (std::uint32_t kb = k0, ke = 0; kb < k1; kb = ke) {
    ke = kb + std::min(pair_block_, k1 - kb);
    classify_block<UpdateHistory>(t, k0, kb, ke, near, n);
    const std::size_t whole_fours = n.touching - (n.touching - touching_done) % 4;
    touching_pair_forces<UpdateHistory>(pairs, work.touching.data() + touching_done,
                                        whole_fours - touching_done, sums);
    touching_done = whole_fours;
    // Near pairs in whole fours too, so that which pairs take the scalar tail does not depend
    // on the block size.
    const std::size_t near_fours = n.near - (n.near - near_done) % 4;
    near_kept += near_forces_of(work, near_done, near_fours, near_kept, pairs);
    near_done = near_fours;
  }
  touching_pair_forces<UpdateHistory>(pairs, work.touching.data() + touching_done,
                                      n.touching - touching_done, sums);
  near_kept += near_forces_of(work, near_done, n.near, near_kept, pairs);
  add_near_forces(work.near_forces.data(), near_kept, sums);
  return n;
}

PairBatch DemSystem::pair_batch(int t, std::uint32_t k0, double dt) {
  const PairWork& work = thread_pairs_[static_cast<std::size_t>(t)];
  PairBatch b;
  b.geom = geom_.data();
  b.motion = motion_.data();
  b.shape = slot_shape_.data();
  b.owner = list_.owner.data();
  b.partner = list_.partner.data();
  b.t_i = work.t_i.data();
  b.t_j = work.t_j.data();
  b.first_pair = k0;
  b.history = list_.history.data();
  b.params = params_.pair.data();
  b.n_shapes = params_.n_shapes;
  b.clip_normal = params_.clip_normal_force;
  b.dt = dt;
  return b;
}

WallBatch DemSystem::wall_batch(double dt, double near) {
  WallBatch b;
  b.geom = geom_.data();
  b.motion = motion_.data();
  b.shape = slot_shape_.data();
  b.walls = walls_.data();
  b.wall_begin = list_.wall_begin.data();
  b.wall = list_.wall.data();
  b.history = list_.wall_history.data();
  b.touching = list_.wall_touching.data();
  b.params = params_.wall.data();
  b.params_flat = params_.wall_flat.data();
  b.clip_normal = params_.clip_normal_force;
  b.dt = dt;
  b.near = near;
  return b;
}

// Ordered reduction over the thread buffers: the same sum for the same thread count. By rod
// index, so the rods' arrays stream through the cache (by slot they would be read in the cell
// order's permutation, which the prefetcher cannot follow).
void DemSystem::sum_thread_forces(std::size_t first, std::size_t end) {
  const std::size_t n_owned = ps_.n_owned;
  for (std::size_t i = first; i < end; ++i) {
    const std::size_t slot = list_.slot[i];
    const RodShape& s = ps_.shapes[ps_.shape[i]];
    // A ghost carries only its contacts here, which go to its owner (compute_forces).
    Vec3 f = i < n_owned ? Vec3(s.mass * gravity_ + ps_.fluid_force[i]) : Vec3::Zero();
    Vec3 tq = i < n_owned ? ps_.fluid_torque[i] : Vec3::Zero();
    for (std::size_t b = 0; b < thread_written_.size(); ++b) {
      const auto [first_written, end_written] = thread_written_[b];
      if (slot < first_written || slot >= end_written) continue;
      f += thread_force_[b][slot];
      tq += thread_torque_[b][slot];
    }
    ps_.force[i] = f;
    ps_.torque[i] = tq;
  }
}

// The contact passes in order, each thread over its chunk of slots into its own buffers, then
// the buffers summed per rod with gravity and the fluid's force. `near`: gaps below it may close
// within half a step, so their dashpot share is applied (see near_contact_force); a pure filter,
// so any bound >= dt x the largest surface-point speed gives the same forces.
template <bool UpdateHistory>
void DemSystem::compute_forces(double dt, double near) {
  const std::size_t n = ps_.size();
  update_force_chunks();
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num();
    auto& F = thread_force_[static_cast<std::size_t>(t)];
    auto& T = thread_torque_[static_cast<std::size_t>(t)];
    const Chunk ch{force_chunks_[static_cast<std::size_t>(t)],
                   force_chunks_[static_cast<std::size_t>(t) + 1]};
    // The thread writes only its own slots and its pairs' partners, all at or after its first
    // slot and, in cell order, not far after its last: only that range is cleared and summed.
    std::size_t written_end = ch.end;
    for (std::uint32_t k = list_.begin[ch.begin]; k < list_.begin[ch.end]; ++k)
      written_end = std::max(written_end, std::size_t{list_.partner[k]} + 1);
    thread_written_[static_cast<std::size_t>(t)] = {ch.begin, written_end};
    F.resize(n);
    T.resize(n);
    std::fill(F.begin() + ch.begin, F.begin() + written_end, Vec3::Zero());
    std::fill(T.begin() + ch.begin, T.begin() + written_end, Vec3::Zero());
    const std::uint32_t k0 = list_.begin[ch.begin], k1 = list_.begin[ch.end];
    ForceSums sums;
    sums.force = F.data();
    sums.torque = T.data();
    const PairCounts counts = pair_forces_chunk<UpdateHistory>(t, k0, k1, dt, near, sums);
    WallTally walls;
    wall_contact_forces<UpdateHistory>(wall_batch(dt, near), ch.begin, ch.end, F.data(), T.data(),
                                       walls);
    ThreadStats& st = thread_stats_[static_cast<std::size_t>(t)];
    st.contacts_particle = counts.touching;
    st.contacts_wall = walls.contacts;
    st.max_overlap = std::max(sums.max_overlap, walls.max_overlap);
    st.max_overlap_fraction = std::max(sums.max_overlap_fraction, walls.max_overlap_fraction);
    st.wall_force = walls.force;
#pragma omp barrier
    const Chunk rc = thread_chunk(n, t, threads_);
    sum_thread_forces(rc.begin, rc.end);
  }
  // Contact forces on ghosts belong to their owners (Newton's third law across a cut).
  halo_.reverse_sum_rods(ps_.force, ps_.torque, std::min(ps_.n_owned, n));
  if constexpr (UpdateHistory) {
    ThreadStats all;
    for (const auto& st : thread_stats_) {
      all.contacts_particle += st.contacts_particle;
      all.contacts_wall += st.contacts_wall;
      all.max_overlap = std::max(all.max_overlap, st.max_overlap);
      all.max_overlap_fraction = std::max(all.max_overlap_fraction, st.max_overlap_fraction);
      all.wall_force += st.wall_force;
    }
    last_.wall_force = all.wall_force;
    last_.contacts_particle = all.contacts_particle;
    last_.contacts_wall = all.contacts_wall;
    last_.max_overlap = all.max_overlap;
    last_.max_overlap_fraction = all.max_overlap_fraction;
  }
}

void DemSystem::step(double dt) {
  ensure_list();
  std::size_t n = ps_.size();
  std::size_t n_owned = std::min(ps_.n_owned, n);
  update_shape_constants();
  // The first step of a run evaluates the initial forces (later steps reuse those of the
  // previous step, stored in particles().force/torque).
  if (step_count_ == 0) {
    const auto [v2, w2] = fill_scratch(0);
    compute_forces<false>(dt, near_bound(dt, v2, w2));
  }

  v_half_.resize(n);
  l_half_.resize(n);
  geom_.resize(n);
  motion_.resize(n);
  slot_shape_.resize(n);
  // First half kick and drift, the predicted end-of-step velocities for the velocity-dependent
  // forces, the pair loop's copies and the skin test (kick_drift.hpp, four rods at a time).
  KickDrift kd;
  // The rods' arrays (again after a distributed rebuild, which moves rods in and out).
  const auto point_at_rods = [&] {
    kd.position = ps_.position.data();
    kd.orientation = ps_.orientation.data();
    kd.axis = ps_.axis.data();
    kd.velocity = ps_.velocity.data();
    kd.omega = ps_.omega.data();
    kd.force = ps_.force.data();
    kd.torque = ps_.torque.data();
    kd.shape = ps_.shape.data();
    kd.v_half = v_half_.data();
    kd.l_half = l_half_.data();
  };
  point_at_rods();
  kd.shapes = shape_constants_.data();
  kd.geom = geom_.data();
  kd.motion = motion_.data();
  kd.slot_shape = slot_shape_.data();
  kd.slot = list_.slot.data();
  kd.cap_minus = list_.caps_minus_at_build();
  kd.cap_plus = list_.caps_plus_at_build();
  kd.skin_limit2 = list_.skin_limit2();
  kd.dt = dt;
  double v2 = 0, w2 = 0;
  int moved = 0;
#pragma omp parallel num_threads(threads_) reduction(max : v2, w2) reduction(| : moved)
  {
    const Chunk ch = thread_chunk(n_owned, omp_get_thread_num(), threads_);
    const KickDriftResult r = kick_drift(kd, ch.begin, ch.end);
    v2 = r.v2;
    w2 = r.w2;
    moved = r.moved ? 1 : 0;
  }
  double near = dt * (std::sqrt(v2) + std::sqrt(w2));
  if (distributed_) {
    // One decision for all processes: a rod beyond half the skin anywhere rebuilds everywhere.
    // With it, in the same reduction, the whole bed's fastest rod and fastest spin.
    std::array<double, 3> most{moved != 0 ? 1.0 : 0.0, v2, w2};
    comm_.max_in_place(most);
    if (most[0] > 0) {
      recut_if_unbalanced();
      rebuild_distributed(list_.records(), nullptr);
      n = ps_.size();
      n_owned = ps_.n_owned;
      (void)fill_scratch(0);  // the copies of the rods that arrived and of the new ghosts
      point_at_rods();
    } else {
      refresh_ghosts(ps_, halo_.rod_plan(), comm_);
      (void)fill_scratch(n_owned);  // the ghosts' copies
    }
    // The bound of the whole bed, as in one process: the wall law's choice of a rod lying flat
    // (both caps within `near` of a wall) depends on it. The fastest rod and the fastest
    // spinning one may live on different processes: each maximum is taken over all on its own.
    near = dt * (std::sqrt(most[1]) + std::sqrt(most[2]));
  } else {
    if (n_owned < n) {  // ghosts
      const auto [gv2, gw2] = fill_scratch(n_owned);
      near = std::max(near, dt * (std::sqrt(gv2) + std::sqrt(gw2)));
    }
    if (moved != 0) {
      rebuild_neighbours();
      store_rods_in_slot_order();
      (void)fill_scratch(0);  // the copies move to the new slots (same maxima: `near` stands)
    }
  }
  compute_forces<true>(dt, near);
  // the walls' force acts for half a step on either side of this force evaluation
  wall_impulse_ += dt * last_.wall_force;
  // Second half kick with the new forces.
#pragma omp parallel num_threads(threads_)
  {
    const Chunk ch = thread_chunk(n_owned, omp_get_thread_num(), threads_);
    second_half_kick(kd, ch.begin, ch.end);
  }
  time_ += dt;
  ++step_count_;
}

// Sums and maxima over all processes (parallel/communicator.hpp) of this process's owned rods.
DemStats DemSystem::stats() const {
  DemStats s = last_;
  double kt = 0, kr = 0;
  const std::size_t n_owned = std::min(ps_.n_owned, ps_.size());
  for (std::size_t i = 0; i < n_owned; ++i) {
    const RodShape& sh = ps_.shapes[ps_.shape[i]];
    kt += 0.5 * sh.mass * ps_.velocity[i].squaredNorm();
    const Vec3 wb = ps_.orientation[i].conjugate() * ps_.omega[i];
    kr += 0.5 * wb.dot(principal_moments(sh).cwiseProduct(wb));
  }
  s.kinetic_translational = comm_.sum(kt);
  s.kinetic_rotational = comm_.sum(kr);
  s.contacts_particle = comm_.sum(last_.contacts_particle);
  s.contacts_wall = comm_.sum(last_.contacts_wall);
  s.max_overlap = comm_.max(last_.max_overlap);
  s.max_overlap_fraction = comm_.max(last_.max_overlap_fraction);
  s.wall_force = comm_.sum(last_.wall_force);
  return s;
}

std::vector<int> DemSystem::coordination_numbers() const {
  const std::size_t n_owned = std::min(ps_.n_owned, ps_.size());
  std::vector<int> cn(n_owned, 0);
  if (!list_.built_for(ps_)) return cn;
  // Counted on ghosts too, and those counts sent to the owners: a pair across a cut is listed
  // on one side only.
  std::vector<Vec3> counts(ps_.size(), Vec3::Zero());
  for (std::size_t a = 0; a < ps_.size(); ++a)
    for (std::uint32_t k = list_.begin[a]; k < list_.begin[a + 1]; ++k) {
      if (!list_.touching[k]) continue;
      counts[list_.order[a]][0] += 1;
      counts[list_.order[list_.partner[k]]][0] += 1;
    }
  if (distributed_) halo_.reverse_sum_rods(counts, n_owned);
  for (std::size_t i = 0; i < n_owned; ++i) cn[i] = static_cast<int>(counts[i][0]);
  return cn;
}

}  // namespace rodbed
