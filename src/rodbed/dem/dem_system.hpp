// The DEM engine: rods (spherocylinders) with linear spring-dashpot contacts, Coulomb and rolling
// friction, plane walls, a Verlet neighbour list and a second-order integrator (velocity Verlet
// for translation, a symplectic splitting of Euler's equations for rotation).
//
// State that determines the future of a run is all visible: the ParticleStore arrays (including
// force and torque of the last step, used by the first half kick), the contact records, time and
// step count, and the neighbour list's reference (neighbour_reference(): the positions and axes
// of its last build, from which its pairs, their order and the skin test follow). Saving reads
// them and changes nothing; restore_neighbours() rebuilds the very list they describe, so a run
// continued from saved state is bit-identical to the uninterrupted one, wherever it stopped. At
// step_count() == 0 the first step computes the forces of the initial state itself instead of
// trusting `force`.
//
// Rod indices are not stable: at the neighbour-list rebuilds inside step() the rods are stored
// in the list's cell order (IDs move with them; see store_rods_in_slot_order). Code that keeps
// per-rod data across steps keys it by ID, or refreshes it when reorders() changes. Nothing
// else reorders: rebuild_neighbours(), import_contacts(), restore_neighbours() and saving or
// loading a state keep the store as it is.
#pragma once

#include "rodbed/dem/dem_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/dem/body_records.hpp"
#include "rodbed/dem/contact_params.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/dem_settings.hpp"
#include "rodbed/dem/neighbour_list.hpp"
#include "rodbed/dem/neighbour_reference.hpp"
#include "rodbed/dem/pair_contacts.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/dem/wall_contacts.hpp"
#include "rodbed/dem/walls.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/halo.hpp"

namespace rodbed {

struct DemStats {
  std::size_t contacts_particle = 0, contacts_wall = 0;
  double max_overlap = 0;                                    // m
  double max_overlap_fraction = 0;                           // of the smaller diameter
  double kinetic_translational = 0, kinetic_rotational = 0;  // J
  Vec3 wall_force = Vec3::Zero();  // sum of the walls' (and plate's) forces on the rods (N)
};

class DemSystem {
 public:
  // No rods yet; shapes, walls, contact parameters, gravity, skin and threads from S.
  explicit DemSystem(const DemSettings& s);
  // The settings of case C (DemSettings::from_case).
  explicit DemSystem(const Case& c) : DemSystem(DemSettings::from_case(c)) {}

  ParticleStore& particles() { return ps_; }
  [[nodiscard]] const ParticleStore& particles() const { return ps_; }
  [[nodiscard]] const std::vector<Wall>& walls() const { return walls_; }
  // The processes the bed is spread over (global reductions; parallel/communicator.hpp).
  [[nodiscard]] const Communicator& communicator() const { return comm_; }
  [[nodiscard]] const Halo& halo() const { return halo_; }
  // Spreads the bed over the processes of COMM, one block of D each (collective; D is this
  // process's view of the cuts). From here on the store holds this process's rods followed by
  // ghosts, and the rods present are sent to their owners at the next build. With one process
  // nothing changes. The ghost width D needs: ghost_width() below.
  void distribute(const Decomposition& d, const Communicator& comm);
  [[nodiscard]] bool distributed() const { return distributed_; }
  // Busiest process's DEM cost over the mean at the last rebuild (1 in one process), and how
  // many times the bed was cut afresh because it exceeded DemSettings::rebalance_above.
  [[nodiscard]] double imbalance() const { return imbalance_; }
  [[nodiscard]] std::size_t recuts() const { return recuts_; }
  // What the re-cuts balance (dem/dem_cost.hpp): the DEM's work, or with a cut gas grid the
  // gas cells' too.
  void set_cost_weights(const CostWeights& w) { cost_weights_ = w; }
  // The reach of a contact beyond a block: the longest rod (tip to tip) plus the skin.
  [[nodiscard]] double ghost_width() const;
  // Whole-bed views for saving on the root (collective): every process's owned rods, in ID
  // order, with the reference of their last build; and every process's contact records.
  // One process: the store and reference as they are.
  // PER_ROD (one value per owned rod, e.g. coordination numbers) is gathered alike.
  void gather(ParticleStore& rods, NeighbourReference& ref, std::vector<ContactRecord>& records,
              std::vector<int>* per_rod = nullptr) const;
  [[nodiscard]] const ContactParams& contact_params() const { return params_; }
  // New contact parameters from here on (the packing pours with its own friction); contact
  // history is kept.
  void set_contact(const ContactSpec& spec);

  // One DEM step: gravity + fluid_force/fluid_torque (held fixed) + contacts, then integrate.
  void step(double dt);

  [[nodiscard]] double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  [[nodiscard]] long long step_count() const { return step_count_; }
  void set_step_count(long long n) { step_count_ = n; }

  [[nodiscard]] DemStats stats() const;  // of the last step
  // Sum over the steps of the walls' force on the rods times the step (N s): what the walls and
  // the bottom plate carried, measured at the contacts (a diagnostic; not checkpointed).
  [[nodiscard]] const Vec3& wall_impulse() const { return wall_impulse_; }
  // Per owned rod: number of particle contacts with overlap > 0 at the last step.
  [[nodiscard]] std::vector<int> coordination_numbers() const;
  [[nodiscard]] std::vector<ContactRecord> export_contacts() const;
  void import_contacts(const std::vector<ContactRecord>& records);
  // Rebuild the neighbour list now from the current positions (after rods were added or moved
  // by hand). History is carried over. Not for saving or restoring state: see below.
  void rebuild_neighbours();
  // What the neighbour list was built from, by the store's present order (a reorder of the
  // store must permute it alike); empty before the first build.
  [[nodiscard]] NeighbourReference neighbour_reference() const;
  // Builds the neighbour list that REF describes (the rods' present order kept, no reorder),
  // with history from RECORDS: the list a saved run had. Without a reference for these rods
  // (older checkpoints, a packed bed from elsewhere) it builds from the current positions.
  void restore_neighbours(const std::vector<ContactRecord>& records, const NeighbourReference& ref);

  // Pairs per block of the contact loop (pair_forces_chunk): a positive multiple of 4. The sums
  // are the same, bit for bit, for every block size; only the cache use differs.
  void set_pair_block(std::uint32_t pairs);
  // Whether step() stores the rods in cell order at its rebuilds (default on; the physics is
  // the same either way), and how many times it has reordered them.
  void set_spatial_order(bool on) { spatial_order_ = on; }
  [[nodiscard]] bool spatial_order() const { return spatial_order_; }
  [[nodiscard]] std::size_t reorders() const { return reorders_; }

  [[nodiscard]] int threads() const { return threads_; }
  void set_threads(int n);
  [[nodiscard]] std::size_t neighbour_builds() const { return list_.builds(); }
  [[nodiscard]] std::size_t pair_list_size() const { return list_.partner.size(); }
  [[nodiscard]] const Vec3& gravity() const { return gravity_; }
  void set_gravity(const Vec3& g) { gravity_ = g; }

 private:
  // Forces and torques of the current positions into particles().force/torque. `near` bounds
  // dt x the fastest surface point (from fill_scratch or the step's fused loop).
  template <bool UpdateHistory>
  void compute_forces(double dt, double near);
  // The passes of compute_forces (see there).
  struct PairCounts {
    std::size_t touching = 0, near = 0;
  };
  // Pass 1 over the pairs [kb, ke) of thread t's chunk, which starts at pair k0: appends to the
  // chunk's touching and near lists and their counts.
  template <bool UpdateHistory>
  void classify_block(int t, std::uint32_t k0, std::uint32_t kb, std::uint32_t ke, double near,
                      PairCounts& counts);
  template <bool UpdateHistory>
  PairCounts pair_forces_chunk(int t, std::uint32_t k0, std::uint32_t k1, double dt, double near,
                               ForceSums& sums);
  PairBatch pair_batch(int t, std::uint32_t k0, double dt);
  struct PairWork;
  static std::size_t near_forces_of(PairWork& work, std::size_t from, std::size_t to,
                                    std::size_t kept, const PairBatch& pairs);
  WallBatch wall_batch(double dt, double near);
  void sum_thread_forces(std::size_t first, std::size_t end);
  // The pair loop's copies of rods [first, n); returns the largest |v|^2 and (|w| reach)^2.
  std::pair<double, double> fill_scratch(std::size_t first);
  // dt x (max |v| + max |w| reach) over the whole bed, each maximum over all processes.
  [[nodiscard]] double near_bound(double dt, double v2, double w2) const {
    return dt * (std::sqrt(comm_.max(v2)) + std::sqrt(comm_.max(w2)));
  }
  void ensure_list();
  void store_rods_in_slot_order();
  // The build of a distributed bed: migration, ghosts, list, owned rods into slot order. With
  // REF (a restart) the rods are placed, cut and listed by their positions at the saved build.
  void rebuild_distributed(const std::vector<ContactRecord>& records,
                           const NeighbourReference* ref);
  void store_owned_rods_in_slot_order();
  void update_shape_constants();

  ParticleStore ps_;
  Communicator comm_ = Communicator::single();  // the processes the bed is spread over
  Halo halo_ = Halo::one_process();             // ghosts' forces back to their owners
  bool distributed_ = false;                    // more than one process
  bool needs_distributed_build_ = false;        // rods placed since the last build
  double rebalance_above_ = 1.1;
  CostWeights cost_weights_ = kDemCostWeights;
  double imbalance_ = 1;
  std::size_t recuts_ = 0;
  // At a rebuild: measures the imbalance and, above rebalance_above_, cuts the bed afresh.
  void recut_if_unbalanced();
  // The thread split and process count of the last restored reference (for distribute()).
  std::vector<std::int64_t> restored_chunks_;
  std::int64_t restored_ranks_ = 1;
  std::vector<Wall> walls_;
  ContactParams params_;
  NeighbourList list_;
  Vec3 gravity_;
  double skin_ = 0;
  int threads_ = 1;
  double time_ = 0;
  long long step_count_ = 0;
  bool spatial_order_ = true;
  // About 400 rods' pairs: their records and those of their partners fit the 1 MB L2 of the
  // cores these runs use (BENCHMARKS.md, bed size).
  std::uint32_t pair_block_ = 2048;
  std::size_t reorders_ = 0;

  // Per-step scratch (fully rewritten every step; carries nothing between steps), indexed by the
  // neighbour list's slots (NeighbourList::slot), as are the thread force buffers.
  std::vector<ShapeConstants> shape_constants_;
  // Per thread, the slots [bounds[t], bounds[t + 1]) of the contact loop, of about equal work
  // (the dense bottom of a bed has more contacts per rod than its surface). Set at each
  // neighbour-list build from its pairs and carried contacts, so the same state gives the same
  // chunks (bit-identical runs and restarts).
  std::vector<std::size_t> force_chunks_;
  std::size_t force_chunks_build_ = 0;
  void update_force_chunks();
  std::vector<BodyGeometry> geom_;
  std::vector<BodyMotion> motion_;
  std::vector<std::int32_t> slot_shape_;  // the rods' shapes by slot
  // Rod i's copies for the pair loop (in its slot), and the running maxima of |v|^2 and (|w|
  // reach)^2.
  void store_scratch(std::size_t i, const Vec3& r, const Vec3& p, const Vec3& v, const Vec3& w,
                     double& v2, double& w2) {
    const std::int32_t sh = ps_.shape[i];
    const std::size_t s = list_.slot[i];
    store_body_records(shape_constants_[static_cast<std::size_t>(sh)], r, p, v, w, geom_[s],
                       motion_[s], v2, w2);
    slot_shape_[s] = sh;
  }
  std::vector<Vec3> v_half_, l_half_;  // half-step velocity, world-frame angular momentum
  std::vector<std::vector<Vec3>> thread_force_, thread_torque_;
  std::vector<std::pair<std::size_t, std::size_t>> thread_written_;  // slots [first, end) written
  // Per thread: the closest-point parameters of its pairs and the pairs sorted into touching,
  // near and just separated by the classifying pass (branch-free, see compute_forces).
  struct PairWork {
    std::vector<double> t_i, t_j;
    std::vector<std::uint32_t> touching, near, separated;
    std::vector<std::uint8_t> kind;
    std::vector<NearForce> near_forces;
  };
  std::vector<PairWork> thread_pairs_;
  struct ThreadStats {
    std::size_t contacts_particle = 0, contacts_wall = 0;
    double max_overlap = 0, max_overlap_fraction = 0;
    Vec3 wall_force = Vec3::Zero();
  };
  std::vector<ThreadStats> thread_stats_;
  DemStats last_;
  Vec3 wall_impulse_ = Vec3::Zero();
};

}  // namespace rodbed
