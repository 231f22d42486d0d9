#include "rodbed/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <omp.h>

#include "rodbed/core/error.hpp"
#include "rodbed/dem/permute.hpp"
#include "rodbed/dem/thread_chunks.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

namespace {

// Key of a pair record, smaller ID first.
struct PairKey {
  std::int64_t lo, hi;
  bool operator<(const PairKey& o) const { return lo < o.lo || (lo == o.lo && hi < o.hi); }
  bool operator==(const PairKey& o) const { return lo == o.lo && hi == o.hi; }
};

struct WallKey {
  std::int64_t id;
  std::int32_t wall, end;
  bool operator<(const WallKey& o) const {
    if (id != o.id) return id < o.id;
    if (wall != o.wall) return wall < o.wall;
    return end < o.end;
  }
  bool operator==(const WallKey& o) const { return id == o.id && wall == o.wall && end == o.end; }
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

  // History to carry, sorted by key for binary search.
  std::vector<std::pair<PairKey, Vec3>> pair_hist;
  std::vector<std::pair<WallKey, Vec3>> wall_hist;
  for (const auto& r : carry) {
    if (r.id_j >= 0)
      pair_hist.push_back(
          {{std::min(r.id_i, r.id_j), std::max(r.id_i, r.id_j)},
           r.id_i < r.id_j ? r.tangential_displacement : Vec3(-r.tangential_displacement)});
    else
      wall_hist.push_back({{r.id_i, r.wall, r.end}, r.tangential_displacement});
  }
  std::sort(pair_hist.begin(), pair_hist.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::sort(wall_hist.begin(), wall_hist.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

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
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const Chunk ch = thread_chunk(n, t, threads);
    auto& out = found[static_cast<std::size_t>(t)];
    auto& out_w = found_walls[static_cast<std::size_t>(t)];
    std::vector<std::uint32_t> mine;
    for (std::size_t a = ch.begin; a < ch.end; ++a) {
      const std::size_t i = order[a];
      // Ghosts (rods past n_owned, owned by another process) meet owned rods only: a pair of
      // two ghosts is its owners' to compute, and so are a ghost's walls (parallel/halo.hpp).
      const bool ghost = i >= ps.n_owned;
      const RodShape& si = ps.shapes[ps.shape[i]];
      const Vec3& ri = ps.position[i];
      const int cx = grid.coord(ri[0], grid.origin[0], grid.nx);
      const int cy = grid.coord(ri[1], grid.origin[1], grid.ny);
      const int cz = grid.coord(ri[2], grid.origin[2], grid.nz);
      mine.clear();
      // A slot is its rod's place in the grid's items (cells in index order), so the partners
      // after slot a (each pair is listed once, by its first slot) lie in a's own cell after a
      // and in the neighbour cells of larger index: 13 of the 26. Met in slot order, so `mine`
      // comes out sorted.
      const std::uint32_t own = grid.index(cx, cy, cz);
      for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, grid.nz - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, grid.ny - 1); ++y)
          for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, grid.nx - 1); ++x) {
            const std::uint32_t c = grid.index(x, y, z);
            if (c < own) continue;
            const std::uint32_t first =
                c == own ? static_cast<std::uint32_t>(a) + 1 : grid.start[c];
            for (std::uint32_t b = first; b < grid.start[c + 1]; ++b) {
              const std::uint32_t j = grid.items[b];
              // Across a cut the pair is listed once, by the owner of its smaller-ID rod (whose
              // records carry its spring, dem/rod_distribution.hpp); never for two ghosts.
              if ((ghost || j >= ps.n_owned) && (ps.id[i] < ps.id[j] ? ghost : j >= ps.n_owned))
                continue;
              const RodShape& sj = ps.shapes[ps.shape[j]];
              const Vec3 rij = ps.position[j] - ri;
              const double reach = si.radius + sj.radius + skin;
              const double bound = reach + si.half_shaft() + sj.half_shaft();
              if (rij.squaredNorm() >= bound * bound) continue;
              double ti, tj;
              closest_shaft_parameters(rij, ps.axis[i], si.half_shaft(), ps.axis[j],
                                       sj.half_shaft(), ti, tj);
              const Vec3 d = rij + tj * ps.axis[j] - ti * ps.axis[i];
              if (d.squaredNorm() < reach * reach) mine.push_back(b);
            }
          }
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

  // Carry the history over by global IDs.
  history.assign(partner.size(), Vec3::Zero());
  touching.assign(partner.size(), 0);
  wall_history.assign(2 * wall.size(), Vec3::Zero());
  wall_touching.assign(2 * wall.size(), 0);
  // Each slot's records are its own: the slots over threads.
  if (!pair_hist.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long ss = 0; ss < slots; ++ss)
      for (std::uint32_t k = begin[ss]; k < begin[ss + 1]; ++k) {
        const auto s = static_cast<std::size_t>(ss);
        const std::int64_t a = ps.id[order[s]], b = ps.id[order[partner[k]]];
        const PairKey key{std::min(a, b), std::max(a, b)};
        auto it = std::lower_bound(pair_hist.begin(), pair_hist.end(), key,
                                   [](const auto& e, const PairKey& q) { return e.first < q; });
        if (it != pair_hist.end() && it->first == key) {
          history[k] = a < b ? it->second : Vec3(-it->second);
          touching[k] = 1;
        }
      }
  }
  if (!wall_hist.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long ss = 0; ss < slots; ++ss)
      for (std::uint32_t k = wall_begin[ss]; k < wall_begin[ss + 1]; ++k)
        for (std::int32_t e = 0; e < 2; ++e) {
          const auto s = static_cast<std::size_t>(ss);
          const WallKey key{ps.id[order[s]], static_cast<std::int32_t>(wall[k]), e};
          auto it = std::lower_bound(wall_hist.begin(), wall_hist.end(), key,
                                     [](const auto& x, const WallKey& q) { return x.first < q; });
          if (it != wall_hist.end() && it->first == key) {
            wall_history[2 * k + e] = it->second;
            wall_touching[2 * k + e] = 1;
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
