// Rods between processes (parallel/decomposition.hpp): migration of owned rods to the block
// that holds their centre, the ghost copies of rods within the ghost width of a neighbour's
// block, and the per-step refresh of those copies. The DEM calls them at its neighbour-list
// builds (migration, new ghosts) and every step (refresh); see DemSystem.
//
// A contact record travels with the rod named by its id_i (the smaller ID of a pair, the rod of
// a wall contact): a pair is listed and its spring kept by the process that owns its
// smaller-ID rod (NeighbourList::build), so a contact crossing a cut continues exactly.
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/neighbour_reference.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/parallel/halo.hpp"

namespace rodbed {

// Sends every owned rod of PS whose centre (or, when PLACE is given, PLACE[i]) lies in another
// block to that block's process, with its travelling fields, the per-rod values CARRIED[k][i]
// and the RECORDS whose id_i is its ID; appends what arrives, in rank order. Ghosts must have
// been dropped. Collective: every process calls it.
void migrate_rods(ParticleStore& ps, std::vector<std::vector<Vec3>*> carried,
                  std::vector<ContactRecord>& records, const Decomposition& d,
                  const Communicator& comm, const std::vector<Vec3>* place = nullptr);

// Drops the ghosts of PS and copies every owned rod within the ghost width of a neighbour's
// block to it (what a contact reads: the kGhost fields); returns which rods went where.
[[nodiscard]] RodGhostPlan exchange_ghosts(ParticleStore& ps, const Decomposition& d,
                                           const Communicator& comm);

// The owners' present kGhost fields into the ghosts of PLAN (after the rods moved).
void refresh_ghosts(ParticleStore& ps, const RodGhostPlan& plan, const Communicator& comm);

// One process's part of a bed, as a saved state needs it.
struct LocalBed {
  const ParticleStore& rods;  // owned rods first (ghosts past n_owned are ignored)
  NeighbourReference ref;     // of rods' present order; empty before the first build
  std::vector<ContactRecord> records;
  int threads = 1;
};

struct GatheredBed {
  ParticleStore rods;  // every process's owned rods, by global ID (on the root; empty elsewhere)
  NeighbourReference ref;
  std::vector<ContactRecord> records;
};

// The whole bed on the root, independent of the cut: rods by global ID with their positions
// and axes at the last build, every process's records (sorted) and thread split, and the cut's
// cell blocks. PER_ROD (one value per owned rod) is gathered into the same order, in place.
// Collective.
[[nodiscard]] GatheredBed gather_bed(const LocalBed& local, const Communicator& comm,
                                     const Decomposition& d, std::vector<int>* per_rod = nullptr);

}  // namespace rodbed
