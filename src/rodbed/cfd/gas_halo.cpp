#include "rodbed/cfd/gas_halo.hpp"

#include <algorithm>
#include <stdexcept>

#include "rodbed/cfd/grid.hpp"

namespace rodbed {
namespace {

using Box = LatticeBox;

Box intersection(const Box& a, const Box& b) {
  Box x;
  for (std::size_t d = 0; d < 3; ++d) {
    x.lo[d] = std::max(a.lo[d], b.lo[d]);
    x.hi[d] = std::min(a.hi[d], b.hi[d]);
  }
  return x;
}

// Stored indices of the points of BOX (inside STORED), in (z, y, x) order.
std::vector<std::size_t> stored_indices(const Box& box, const Box& stored) {
  std::vector<std::size_t> out;
  if (box.empty()) return out;
  const int sx = stored.hi[0] - stored.lo[0], sy = stored.hi[1] - stored.lo[1];
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i)
        out.push_back(linear_index(i - stored.lo[0], j - stored.lo[1], k - stored.lo[2], sx, sy));
  return out;
}

std::size_t lattice_of(GasLattice l) {
  return static_cast<std::size_t>(l);
}

}  // namespace

LatticeBox owned_points(const CellBlock& block, const std::array<int, 3>& n, GasLattice lattice) {
  LatticeBox b{block.lo, block.hi};
  if (lattice != GasLattice::cells) {
    const auto d = lattice_of(lattice);
    if (block.hi[d] == n[d]) b.hi[d] = n[d] + 1;  // the grid's top face
  }
  return b;
}

LatticeBox stored_points(const CellBlock& stored, GasLattice lattice) {
  LatticeBox b{stored.lo, stored.hi};
  if (lattice != GasLattice::cells) b.hi[lattice_of(lattice)] += 1;
  return b;
}

int gas_ghost_layers(const Decomposition& decomposition) {
  int layers = 1;
  for (int a = 0; a < 3; ++a)
    layers =
        std::max(layers, decomposition.cell_grid().cells_spanning(a, decomposition.ghost_width()));
  return layers + 1;
}

GasHalo::GasHalo(const Decomposition& decomposition, int ghost_layers, const Communicator& comm)
    : comm_(comm) {
  const auto& blocks = decomposition.cell_blocks();
  const auto& n = decomposition.grid_cells();
  const int me = decomposition.rank();
  if (static_cast<int>(blocks.size()) != comm.size())
    throw std::logic_error("GasHalo: the decomposition has another number of blocks than ranks");
  const CellBlock mine = Grid::ghosted_block(blocks[static_cast<std::size_t>(me)], n, ghost_layers);
  for (int r = 0; r < static_cast<int>(blocks.size()); ++r) {
    if (r == me) continue;
    const auto& theirs_owned = blocks[static_cast<std::size_t>(r)];
    const CellBlock theirs = Grid::ghosted_block(theirs_owned, n, ghost_layers);
    std::array<std::vector<std::size_t>, 4> to, from;
    bool any = false;
    for (std::size_t lu = 0; lu < 4; ++lu) {
      const auto l = static_cast<GasLattice>(lu);
      const Box my_stored = stored_points(mine, l);
      // what they store and I own, and what I store and they own, both in global order
      to[lu] =
          stored_indices(intersection(stored_points(theirs, l),
                                      owned_points(blocks[static_cast<std::size_t>(me)], n, l)),
                         my_stored);
      from[lu] =
          stored_indices(intersection(my_stored, owned_points(theirs_owned, n, l)), my_stored);
      any = any || !to[lu].empty() || !from[lu].empty();
    }
    if (!any) continue;
    peers_.push_back(r);
    for (std::size_t l = 0; l < 4; ++l) {
      send_[l].push_back(std::move(to[l]));
      receive_[l].push_back(std::move(from[l]));
    }
  }
}

std::size_t GasHalo::ghost_points(GasLattice lattice) const {
  std::size_t n = 0;
  for (const auto& list : receive_[lattice_of(lattice)]) n += list.size();
  return n;
}

std::vector<ByteBuffer> GasHalo::pack(std::span<const HaloField> fields, const Lists& lists) const {
  std::vector<ByteBuffer> out(peers_.size());
  for (std::size_t k = 0; k < peers_.size(); ++k)
    for (const HaloField& f : fields) {
      const auto c = static_cast<std::size_t>(f.components);
      for (const std::size_t i : lists[lattice_of(f.lattice)][k])
        for (std::size_t a = 0; a < c; ++a) out[k].put(f.values[c * i + a]);
    }
  return out;
}

std::vector<std::size_t> GasHalo::bytes(std::span<const HaloField> fields,
                                        const Lists& lists) const {
  std::vector<std::size_t> out(peers_.size(), 0);
  for (std::size_t k = 0; k < peers_.size(); ++k)
    for (const HaloField& f : fields)
      out[k] += lists[lattice_of(f.lattice)][k].size() * static_cast<std::size_t>(f.components) *
                sizeof(double);
  return out;
}

void GasHalo::refresh(std::span<const HaloField> fields) const {
  if (peers_.empty()) return;
  std::vector<ByteBuffer> in = comm_.exchange(peers_, pack(fields, send_), bytes(fields, receive_));
  for (std::size_t k = 0; k < peers_.size(); ++k)
    for (const HaloField& f : fields) {
      const auto c = static_cast<std::size_t>(f.components);
      for (const std::size_t i : receive_[lattice_of(f.lattice)][k])
        for (std::size_t a = 0; a < c; ++a) f.values[c * i + a] = in[k].get<double>();
    }
}

void GasHalo::reverse_sum(std::span<const HaloField> fields) const {
  if (peers_.empty()) return;
  std::vector<ByteBuffer> in = comm_.exchange(peers_, pack(fields, receive_), bytes(fields, send_));
  for (std::size_t k = 0; k < peers_.size(); ++k)
    for (const HaloField& f : fields) {
      const auto c = static_cast<std::size_t>(f.components);
      for (const std::size_t i : send_[lattice_of(f.lattice)][k])
        for (std::size_t a = 0; a < c; ++a) f.values[c * i + a] += in[k].get<double>();
    }
  refresh(fields);
}

}  // namespace rodbed
