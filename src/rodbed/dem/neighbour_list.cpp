#include "rodbed/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <omp.h>

#include "rodbed/core/error.hpp"
#include "rodbed/dem/permute.hpp"
#include "rodbed/dem/shaft_reach.hpp"
#include "rodbed/dem/thread_chunks.hpp"

namespace rodbed {

namespace {

// Slot of a rod by its global ID: a table over the span of IDs when they are nearly dense (as
// a run numbers them), otherwise a sorted list.
class SlotsById {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffU;
  SlotsById(const std::vector<std::int64_t>& ids, const std::vector<std::uint32_t>& slot) {
    if (ids.empty()) return;
    const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
    first_ = *lo;
    const auto span = static_cast<std::uint64_t>(*hi - *lo) + 1;
    if (span <= 4 * static_cast<std::uint64_t>(ids.size()) + 64) {
      table_.assign(span, kNone);
      for (std::size_t i = 0; i < ids.size(); ++i)
        table_[static_cast<std::size_t>(ids[i] - first_)] = slot[i];
      return;
    }
    sorted_.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) sorted_.emplace_back(ids[i], slot[i]);
    std::sort(sorted_.begin(), sorted_.end());
  }
  std::uint32_t operator()(std::int64_t id) const {
    if (!table_.empty()) {
      if (id < first_ || static_cast<std::uint64_t>(id - first_) >= table_.size()) return kNone;
      return table_[static_cast<std::size_t>(id - first_)];
    }
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(id, 0U));
    return it != sorted_.end() && it->first == id ? it->second : kNone;
  }

 private:
  std::int64_t first_ = 0;
  std::vector<std::uint32_t> table_;
  std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;
};

// Uniform cell grid over the bounding box of the rod centres, cells at least `cell` wide.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double inv_size = 0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> start;  // CSR over cells
  std::vector<std::uint32_t> items;  // rod indices, by cell

  [[nodiscard]] int coord(double x, double o, int n) const {
    const int c = static_cast<int>(std::floor((x - o) * inv_size));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
  }
  // Rods by cell; within a cell by global ID (then index), so the order depends on where the
  // rods are and who they are, not on how the store happens to be ordered: a store already in
  // this order keeps it, and a reordered store gets the same list as the original.
  void build(const std::vector<Vec3>& pos, const std::vector<std::int64_t>& ids, double cell) {
    const std::size_t n = pos.size();
    Vec3 lo = pos[0], hi = pos[0];
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& p = pos[i];
      // A grid over an infinite box cannot be sized.
      if (!p.allFinite())
        throw RunError(fmt::format("neighbour list: rod {} has a non-finite position", ids[i]));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Coarsen if a stray rod would make the grid huge (correctness does not depend on it).
    const Vec3 ext = hi - lo;
    double size = cell;
    while ((ext[0] / size + 1) * (ext[1] / size + 1) * (ext[2] / size + 1) > 4.0 * double(n) + 64)
      size *= 1.5;
    origin = lo;
    inv_size = 1.0 / size;
    nx = static_cast<int>(ext[0] * inv_size) + 1;
    ny = static_cast<int>(ext[1] * inv_size) + 1;
    nz = static_cast<int>(ext[2] * inv_size) + 1;
    const std::size_t ncell = std::size_t(nx) * ny * nz;
    start.assign(ncell + 1, 0);
    std::vector<std::uint32_t> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = index(coord(pos[i][0], origin[0], nx), coord(pos[i][1], origin[1], ny),
                         coord(pos[i][2], origin[2], nz));
      ++start[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
    items.resize(n);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    const auto by_id = [&ids](std::uint32_t a, std::uint32_t b) {
      return ids[a] < ids[b] || (ids[a] == ids[b] && a < b);
    };
    for (std::size_t c = 0; c < ncell; ++c) {
      const auto first = items.begin() + start[c], last = items.begin() + start[c + 1];
      if (!std::is_sorted(first, last, by_id)) std::sort(first, last, by_id);
    }
  }
  [[nodiscard]] std::uint32_t index(int x, int y, int z) const {
    return static_cast<std::uint32_t>((z * ny + y) * nx + x);
  }
};

}  // namespace

void NeighbourList::build(const ParticleStore& ps, const std::vector<Wall>& walls, double skin,
                          int threads, const std::vector<ContactRecord>& carry) {
  const std::size_t n = ps.size();
  skin_ = skin;
  built_ = true;
  ++builds_;
  built_ids_ = ps.id;
  built_position_ = ps.position;
  built_axis_ = ps.axis;
  cap_minus_.resize(n);
  cap_plus_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = ps.shapes[ps.shape[i]].half_shaft();
    cap_minus_[i] = ps.position[i] - h * ps.axis[i];
    cap_plus_[i] = ps.position[i] + h * ps.axis[i];
  }

  begin.assign(n + 1, 0);
  wall_begin.assign(n + 1, 0);
  partner.clear();
  wall.clear();
  if (n == 0) {
    owner.clear();
    order.clear();
    slot.clear();
    history.clear();
    touching.clear();
    wall_history.clear();
    wall_touching.clear();
    return;
  }

  double max_reach = 0;  // largest tip-to-tip length
  for (const auto& s : ps.shapes) max_reach = std::max(max_reach, s.total_length());
  CellGrid grid;
  grid.build(ps.position, ps.id, max_reach + skin);
  order = grid.items;  // rods by cell
  slot.resize(n);
  for (std::size_t a = 0; a < n; ++a) slot[order[a]] = static_cast<std::uint32_t>(a);

  // Each thread collects the partners of a contiguous range of slots; concatenated in order.
  std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(threads));
  std::vector<std::vector<std::uint32_t>> found_walls(static_cast<std::size_t>(threads));
  // The rods' records by slot (shaft_reach.hpp), so that a cell's candidates lie side by side.
  slot_geometry_.resize(8 * n);
  const bool any_ghosts = ps.n_owned < n;
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (long long bb = 0; bb < static_cast<long long>(n); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      const std::size_t j = order[b];
      const RodShape& sj = ps.shapes[ps.shape[j]];
      double* g = slot_geometry_.data() + 8 * b;
      for (int d = 0; d < 3; ++d) {
        g[d] = ps.position[j][d];
        g[3 + d] = ps.axis[j][d];
      }
      g[6] = sj.half_shaft();
      g[7] = sj.radius;
    }
    const int t = omp_get_thread_num();
    const Chunk ch = thread_chunk(n, t, threads);
    auto& out = found[static_cast<std::size_t>(t)];
    auto& out_w = found_walls[static_cast<std::size_t>(t)];
    std::vector<std::uint32_t> mine, candidates;
    const double* geom = slot_geometry_.data();
    for (std::size_t a = ch.begin; a < ch.end; ++a) {
      const std::size_t i = order[a];
      // Ghosts (rods past n_owned, owned by another process) meet owned rods only: a pair of
      // two ghosts is its owners' to compute, and so are a ghost's walls (parallel/halo.hpp).
      const bool ghost = i >= ps.n_owned;
      const RodShape& si = ps.shapes[ps.shape[i]];
      const Vec3& ri = ps.position[i];
      const double* gi = geom + 8 * a;
      const int cx = grid.coord(ri[0], grid.origin[0], grid.nx);
      const int cy = grid.coord(ri[1], grid.origin[1], grid.ny);
      const int cz = grid.coord(ri[2], grid.origin[2], grid.nz);
      // A slot is its rod's place in the grid's items (cells in index order), so the partners
      // after slot a (each pair is listed once, by its first slot) lie in a's own cell after a
      // and in the neighbour cells of larger index: 13 of the 26. Met in slot order, so `mine`
      // comes out sorted.
      const std::uint32_t own = grid.index(cx, cy, cz);
      const int z0 = std::max(cz - 1, 0), z1 = std::min(cz + 1, grid.nz - 1);
      const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, grid.ny - 1);
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, grid.nx - 1);
      const auto first_of = [&](std::uint32_t c) {
        return c == own ? static_cast<std::uint32_t>(a) + 1 : grid.start[c];
      };
      std::size_t most = 0;
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const std::uint32_t c = grid.index(x, y, z);
            if (c >= own) most += grid.start[c + 1] - first_of(c);
          }
      candidates.resize(most);
      // Centres closer than the reach plus both half shafts: written always, kept when they
      // pass (whether a pair passes is a coin toss for the branch predictor).
      std::size_t kept = 0;
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const std::uint32_t c = grid.index(x, y, z);
            if (c < own) continue;
            for (std::uint32_t b = first_of(c); b < grid.start[c + 1]; ++b) {
              const double* gj = geom + 8 * std::size_t{b};
              const double dx = gj[0] - gi[0], dy = gj[1] - gi[1], dz = gj[2] - gi[2];
              const double reach = gi[7] + gj[7] + skin;
              const double bound = reach + gi[6] + gj[6];
              bool pass = dx * dx + dy * dy + dz * dz < bound * bound;
              if (any_ghosts) {
                // Across a cut the pair is listed once, by the owner of its smaller-ID rod
                // (whose records carry its spring, dem/rod_distribution.hpp); never for two
                // ghosts.
                const std::uint32_t j = grid.items[b];
                if ((ghost || j >= ps.n_owned) && (ps.id[i] < ps.id[j] ? ghost : j >= ps.n_owned))
                  pass = false;
              }
              candidates[kept] = b;
              kept += pass ? 1 : 0;
            }
          }
      mine.clear();
      shafts_within_reach(geom, static_cast<std::uint32_t>(a), candidates.data(), kept, skin, mine);
      begin[a + 1] = static_cast<std::uint32_t>(mine.size());
      out.insert(out.end(), mine.begin(), mine.end());
      std::uint32_t nw = 0;
      for (std::size_t w = 0; w < (ghost ? 0 : walls.size()); ++w) {
        const double gap_m = (cap_minus_[i] - walls[w].point).dot(walls[w].normal);
        const double gap_p = (cap_plus_[i] - walls[w].point).dot(walls[w].normal);
        if (std::min(gap_m, gap_p) < si.radius + skin) {
          out_w.push_back(static_cast<std::uint32_t>(w));
          ++nw;
        }
      }
      wall_begin[a + 1] = nw;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    begin[i + 1] += begin[i];
    wall_begin[i + 1] += wall_begin[i];
  }
  partner.reserve(begin[n]);
  wall.reserve(wall_begin[n]);
  for (int t = 0; t < threads; ++t) {
    partner.insert(partner.end(), found[t].begin(), found[t].end());
    wall.insert(wall.end(), found_walls[t].begin(), found_walls[t].end());
  }

  owner.resize(partner.size());
  const auto slots = static_cast<long long>(n);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long aa = 0; aa < slots; ++aa) {
    const auto a = static_cast<std::size_t>(aa);
    std::fill(owner.begin() + begin[a], owner.begin() + begin[a + 1],
              static_cast<std::uint32_t>(a));
  }

  // Carry the history over by global IDs: each record to its pair's place in the new list (the
  // row of its first slot, found among the row's few sorted partners). The first record of a
  // pair or wall end counts, should the carry hold two.
  history.assign(partner.size(), Vec3::Zero());
  touching.assign(partner.size(), 0);
  wall_history.assign(2 * wall.size(), Vec3::Zero());
  wall_touching.assign(2 * wall.size(), 0);
  if (carry.empty()) return;
  const SlotsById slot_of(ps.id, slot);
  for (const ContactRecord& r : carry) {
    const std::uint32_t si = slot_of(r.id_i);
    if (si == SlotsById::kNone) continue;
    if (r.id_j >= 0) {
      const std::uint32_t sj = slot_of(r.id_j);
      if (sj == SlotsById::kNone) continue;
      const std::uint32_t first = std::min(si, sj), second = std::max(si, sj);
      const auto row_begin = partner.begin() + begin[first];
      const auto row_end = partner.begin() + begin[first + 1];
      const auto it = std::lower_bound(row_begin, row_end, second);
      if (it == row_end || *it != second) continue;
      const auto k = static_cast<std::size_t>(it - partner.begin());
      if (touching[k] != 0) continue;
      // the record's displacement is of id_j relative to id_i; the list's of partner to row
      const bool same_way = (r.id_i < r.id_j) == (ps.id[order[first]] < ps.id[order[second]]);
      history[k] = same_way ? r.tangential_displacement : Vec3(-r.tangential_displacement);
      touching[k] = 1;
    } else if (r.end == 0 || r.end == 1) {
      for (std::uint32_t k = wall_begin[si]; k < wall_begin[si + 1]; ++k) {
        const std::size_t e = 2 * std::size_t{k} + static_cast<std::size_t>(r.end);
        if (static_cast<std::int32_t>(wall[k]) != r.wall || wall_touching[e] != 0) continue;
        wall_history[e] = r.tangential_displacement;
        wall_touching[e] = 1;
      }
    }
  }
}

void NeighbourList::renumber_rods(const std::vector<std::uint32_t>& gather) {
  permute_by_gather(built_ids_, gather);
  permute_by_gather(cap_minus_, gather);
  permute_by_gather(cap_plus_, gather);
  permute_by_gather(built_position_, gather);
  permute_by_gather(built_axis_, gather);
  permute_by_gather(slot, gather);
  for (std::size_t k = 0; k < slot.size(); ++k) order[slot[k]] = static_cast<std::uint32_t>(k);
}

void NeighbourList::renumber_rods_to_slots() {
  permute_by_gather(built_ids_, order);
  permute_by_gather(cap_minus_, order);
  permute_by_gather(cap_plus_, order);
  permute_by_gather(built_position_, order);
  permute_by_gather(built_axis_, order);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  slot = order;
}

std::vector<ContactRecord> NeighbourList::records() const {
  std::vector<ContactRecord> out;
  if (!built_) return out;
  const std::size_t n = built_ids_.size();
  for (std::size_t s = 0; s < n; ++s) {
    const std::int64_t id_s = built_ids_[order[s]];
    for (std::uint32_t k = begin[s]; k < begin[s + 1]; ++k) {
      if (!touching[k] && history[k].isZero(0)) continue;
      const std::int64_t a = id_s, b = built_ids_[order[partner[k]]];
      ContactRecord r;
      r.id_i = std::min(a, b);
      r.id_j = std::max(a, b);
      r.tangential_displacement = a < b ? history[k] : Vec3(-history[k]);
      out.push_back(r);
    }
    for (std::uint32_t k = wall_begin[s]; k < wall_begin[s + 1]; ++k)
      for (std::int32_t e = 0; e < 2; ++e) {
        if (!wall_touching[2 * k + e] && wall_history[2 * k + e].isZero(0)) continue;
        ContactRecord r;
        r.id_i = id_s;
        r.id_j = -1;
        r.wall = static_cast<std::int32_t>(wall[k]);
        r.end = e;
        r.tangential_displacement = wall_history[2 * k + e];
        out.push_back(r);
      }
  }
  return out;
}

}  // namespace rodbed
