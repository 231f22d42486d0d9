// The gas grid's exchanges between processes when the grid is cut (each process owns the cells
// of its block, parallel/decomposition.hpp, and stores a ghost layer of its neighbours' cells
// around them, cfd/grid.hpp): the owners' values copied into the ghosts (refresh), and values
// accumulated on ghost cells added into their owners' (reverse sum: the satellites of a rod near
// a cut deposit into the neighbour's cells, never into the rod's own cell).
// Who owns what: a cell belongs to the block that contains it; a face of the velocity component
// normal to axis d belongs to the cell above it along d, the top face of the grid to the cell
// below it. The lists of what goes where are built once from the decomposition, every entry in
// the global (z, y, x) order of its lattice, so both sides of a message agree on its layout.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {

// The lattices of the staggered grid: the faces normal to x, y and z, and the cell centres.
enum class GasLattice { x_faces = 0, y_faces = 1, z_faces = 2, cells = 3 };

// A box [lo, hi) of lattice points, global indices.
struct LatticeBox {
  std::array<int, 3> lo{}, hi{};
  [[nodiscard]] bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
  [[nodiscard]] long long count() const {
    return empty() ? 0 : static_cast<long long>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
};
// The points of LATTICE that a block of cells of a grid of N cells owns.
[[nodiscard]] LatticeBox owned_points(const CellBlock& block, const std::array<int, 3>& n,
                                      GasLattice lattice);
// The points of LATTICE stored with a block of cells: its cells, or all their faces.
[[nodiscard]] LatticeBox stored_points(const CellBlock& stored, GasLattice lattice);

// One field held on the stored part of a lattice; `components` doubles per point (1, or 3 for
// a Vec3 field stored as three packed doubles).
struct HaloField {
  GasLattice lattice;
  std::span<double> values;
  int components = 1;
};

// Ghost layers a gas grid cut along DECOMPOSITION's blocks needs: as many cells as its ghost
// width (the longest rod plus the skin: the farthest a satellite of an owned rod lies from its
// block) spans on the widest axis, plus one for the stencils of the pressure gradient and of the
// trilinear interpolants there.
[[nodiscard]] int gas_ghost_layers(const Decomposition& decomposition);

class GasHalo {
 public:
  // The exchanges of this process (comm's rank) for blocks grown by GHOST_LAYERS cells.
  GasHalo(const Decomposition& decomposition, int ghost_layers, const Communicator& comm);

  // Owners' values into every ghost point of FIELDS: one message each way per neighbour.
  void refresh(std::span<const HaloField> fields) const;
  void refresh(const HaloField& field) const { refresh(std::span<const HaloField>(&field, 1)); }
  // Ghost values added into their owners' (each owner adds what its neighbours sent in ascending
  // rank order, after its own value), then refreshed: every copy ends with the owner's sum.
  void reverse_sum(std::span<const HaloField> fields) const;

  [[nodiscard]] const std::vector<int>& peers() const { return peers_; }
  // Points of LATTICE this process receives per refresh, summed over its peers.
  [[nodiscard]] std::size_t ghost_points(GasLattice lattice) const;

 private:
  using Lists = std::array<std::vector<std::vector<std::size_t>>, 4>;  // [lattice][peer]
  [[nodiscard]] std::vector<ByteBuffer> pack(std::span<const HaloField> fields,
                                             const Lists& lists) const;
  [[nodiscard]] std::vector<std::size_t> bytes(std::span<const HaloField> fields,
                                               const Lists& lists) const;
  Communicator comm_;
  std::vector<int> peers_;  // ascending
  Lists send_;              // stored indices of owned points each peer holds as ghosts
  Lists receive_;           // stored indices of ghost points each peer owns
};

}  // namespace rodbed
