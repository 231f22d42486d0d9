#include "rodbed/dem/rod_distribution.hpp"

#include <algorithm>
#include <unordered_map>

#include "rodbed/core/error.hpp"
#include "rodbed/dem/rod_pack.hpp"

namespace rodbed {

void migrate_rods(ParticleStore& ps, std::vector<std::vector<Vec3>*> carried,
                  std::vector<ContactRecord>& records, const Decomposition& d,
                  const Communicator& comm, const std::vector<Vec3>* place) {
  if (ps.n_owned != ps.size()) throw RunError("migrate_rods: drop the ghosts first");
  const std::size_t n = ps.size();
  const auto p = static_cast<std::size_t>(comm.size());
  for (const auto* c : carried)
    if (c->size() != n) throw RunError("migrate_rods: a carried array has the wrong length");
  std::vector<int> dest(n);
  std::unordered_map<std::int64_t, int> leaving;  // ID -> destination
  for (std::size_t i = 0; i < n; ++i) {
    dest[i] = d.owner_of(place ? (*place)[i] : ps.position[i]);
    if (dest[i] != comm.rank()) leaving.emplace(ps.id[i], dest[i]);
  }
  // Rods and their records per destination; the rods that stay keep their order.
  std::vector<ByteBuffer> rods_to(p), records_to(p);
  std::vector<std::uint32_t> stay;
  stay.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (dest[i] == comm.rank()) {
      stay.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    ByteBuffer& out = rods_to[static_cast<std::size_t>(dest[i])];
    pack_rod(ps, i, out, kTravels);
    for (const auto* c : carried) detail::put_value(out, (*c)[i]);
  }
  std::vector<ContactRecord> kept;
  kept.reserve(records.size());
  for (const ContactRecord& r : records) {
    const auto it = leaving.find(r.id_i);
    if (it == leaving.end()) {
      kept.push_back(r);
      continue;
    }
    pack_contact(r, records_to[static_cast<std::size_t>(it->second)]);
  }
  // Compact the staying rods in place (stay is increasing, so each move goes down or nowhere).
  for (std::size_t k = 0; k < stay.size(); ++k) {
    if (stay[k] == k) continue;
    ps.swap_rods(k, stay[k]);
    for (auto* c : carried) std::swap((*c)[k], (*c)[stay[k]]);
  }
  ps.truncate(stay.size());
  for (auto* c : carried) c->resize(stay.size());
  std::vector<ByteBuffer> rods_in = comm.all_to_all(rods_to);
  std::vector<ByteBuffer> records_in = comm.all_to_all(records_to);
  for (std::size_t r = 0; r < p; ++r) {
    while (!rods_in[r].fully_read()) {
      (void)unpack_rod(rods_in[r], ps, kTravels);
      for (auto* c : carried) c->push_back(detail::get_value<Vec3>(rods_in[r]));
    }
    while (!records_in[r].fully_read()) kept.push_back(unpack_contact(records_in[r]));
  }
  ps.n_owned = ps.size();
  records = std::move(kept);
}

RodGhostPlan exchange_ghosts(ParticleStore& ps, const Decomposition& d, const Communicator& comm) {
  ps.truncate(ps.n_owned);
  RodGhostPlan plan;
  plan.peers = d.neighbours();
  const std::size_t np = plan.peers.size();
  plan.sent.resize(np);
  plan.received.resize(np);
  std::vector<ByteBuffer> send(np);
  for (std::size_t k = 0; k < np; ++k)
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (d.within_ghost_width_of(plan.peers[k], ps.position[i])) {
        plan.sent[k].push_back(static_cast<std::uint32_t>(i));
        pack_rod(ps, i, send[k], kGhost);
      }
  std::vector<ByteBuffer> in = comm.exchange(plan.peers, send);
  plan.received_bytes.resize(np);
  for (std::size_t k = 0; k < np; ++k) {
    plan.received_bytes[k] = in[k].size();  // each refresh sends the same fields of the same rods
    plan.received[k].first = ps.size();
    while (!in[k].fully_read()) (void)unpack_rod(in[k], ps, kGhost);
    plan.received[k].second = ps.size();
  }
  return plan;
}

void refresh_ghosts(ParticleStore& ps, const RodGhostPlan& plan, const Communicator& comm) {
  const std::size_t np = plan.peers.size();
  if (np == 0) return;
  std::vector<ByteBuffer> send(np);
  for (std::size_t k = 0; k < np; ++k)
    for (const std::uint32_t i : plan.sent[k]) pack_rod(ps, i, send[k], kGhost);
  std::vector<ByteBuffer> in = comm.exchange(plan.peers, send, plan.received_bytes);
  for (std::size_t k = 0; k < np; ++k) {
    for (std::size_t g = plan.received[k].first; g < plan.received[k].second; ++g)
      ps.visit_fields([&](const char*, auto& field, unsigned uses) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        if ((uses & kGhost) != 0) field[g] = detail::get_value<T>(in[k]);
      });
    if (!in[k].fully_read())
      throw RunError("ghost refresh: a neighbour sent more rods than planned");
  }
}

}  // namespace rodbed

namespace rodbed {

GatheredBed gather_bed(const LocalBed& local, const Communicator& comm, const Decomposition& d,
                       std::vector<int>* per_rod) {
  const ParticleStore& ps = local.rods;
  const NeighbourReference& mine = local.ref;
  const bool have_ref = mine.position.size() >= ps.n_owned && !mine.position.empty();
  ByteBuffer out;
  out.put(static_cast<std::uint64_t>(ps.n_owned));
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    pack_rod(ps, i, out, kCheckpointed);
    detail::put_value(out, have_ref ? mine.position[i] : ps.position[i]);
    detail::put_value(out, have_ref ? mine.axis[i] : ps.axis[i]);
    out.put(per_rod != nullptr ? (*per_rod)[i] : 0);
  }
  out.put(static_cast<std::uint64_t>(local.records.size()));
  for (const auto& r : local.records) pack_contact(r, out);
  out.put(static_cast<std::uint64_t>(mine.force_chunks.size()));
  for (const auto c : mine.force_chunks) out.put(c);
  std::vector<ByteBuffer> all = comm.gather(out);
  GatheredBed bed;
  bed.rods.shapes = ps.shapes;
  if (per_rod != nullptr) per_rod->clear();
  if (!comm.is_root()) return bed;
  ParticleStore& rods = bed.rods;
  std::vector<Vec3> position, axis;
  std::vector<int> values;
  bool chunks_complete = true;
  std::vector<std::int64_t> chunks;
  for (auto& in : all) {
    const auto n = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < n; ++k) {
      (void)unpack_rod(in, rods, kCheckpointed);
      position.push_back(detail::get_value<Vec3>(in));
      axis.push_back(detail::get_value<Vec3>(in));
      values.push_back(in.get<int>());
    }
    const auto nr = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < nr; ++k) bed.records.push_back(unpack_contact(in));
    const auto nc = in.get<std::uint64_t>();
    chunks_complete = chunks_complete && nc == static_cast<std::uint64_t>(local.threads) + 1;
    for (std::uint64_t k = 0; k < nc; ++k) chunks.push_back(in.get<std::int64_t>());
  }
  rods.n_owned = rods.size();
  // Rods by global ID, so the file does not depend on how the bed was cut.
  std::vector<std::uint32_t> by_id(rods.size());
  for (std::size_t k = 0; k < by_id.size(); ++k) by_id[k] = static_cast<std::uint32_t>(k);
  std::sort(by_id.begin(), by_id.end(),
            [&](std::uint32_t a, std::uint32_t b) { return rods.id[a] < rods.id[b]; });
  rods.permute(by_id);
  const auto by = [&](auto& v) {
    auto copy = v;
    for (std::size_t k = 0; k < by_id.size(); ++k) v[k] = copy[by_id[k]];
  };
  by(position);
  by(axis);
  by(values);
  if (per_rod != nullptr) *per_rod = std::move(values);
  std::sort(bed.records.begin(), bed.records.end(),
            [](const ContactRecord& a, const ContactRecord& b) {
              if (a.id_i != b.id_i) return a.id_i < b.id_i;
              if (a.id_j != b.id_j) return a.id_j < b.id_j;
              if (a.wall != b.wall) return a.wall < b.wall;
              return a.end < b.end;
            });
  if (have_ref) {
    bed.ref.position = std::move(position);
    bed.ref.axis = std::move(axis);
  }
  if (chunks_complete) bed.ref.force_chunks = std::move(chunks);
  bed.ref.ranks = comm.size();
  for (const CellBlock& b : d.cell_blocks()) {
    for (const int v : b.lo) bed.ref.cell_blocks.push_back(v);
    for (const int v : b.hi) bed.ref.cell_blocks.push_back(v);
  }
  return bed;
}

}  // namespace rodbed
