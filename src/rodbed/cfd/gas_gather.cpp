// The whole grid's fields from a grid cut over processes (for output, checkpoints and checks),
// and the stored part of a cut grid from whole fields (a continued run).
#include <array>
#include <stdexcept>
#include <vector>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

// The fields of GasFields, in the order they travel.
template <class Fields>
auto cell_scalars(Fields& f) {
  return std::array{&f.pressure, &f.voidage, &f.voidage_old, &f.exchange_coefficient};
}
template <class Fields>
auto cell_vectors(Fields& f) {
  return std::array{&f.solids_velocity, &f.explicit_source};
}
template <class Fields>
auto face_arrays(Fields& f) {
  return std::array{&f.u, &f.v, &f.w};
}

// Calls fn(global ijk) for the points of BOX in (z, y, x) order.
template <class Fn>
void for_each_point(const LatticeBox& box, Fn&& fn) {
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) fn(i, j, k);
}

// The owned points of one block: packed by its owner, unpacked into the whole grid's fields.
void pack_owned(const GasFields& f, ByteBuffer& out) {
  const Grid& g = f.grid;
  const LatticeBox cells = owned_points(g.owned, g.n, GasLattice::cells);
  for (const auto* a : cell_scalars(f))
    for_each_point(cells, [&](int i, int j, int k) { out.put((*a)[g.index(i, j, k)]); });
  for (const auto* a : cell_vectors(f))
    for_each_point(cells, [&](int i, int j, int k) {
      for (int c = 0; c < 3; ++c) out.put((*a)[g.index(i, j, k)][c]);
    });
  const auto faces = face_arrays(f);
  for (int d = 0; d < 3; ++d)
    for_each_point(owned_points(g.owned, g.n, static_cast<GasLattice>(d)),
                   [&](int i, int j, int k) {
                     out.put((*faces[static_cast<std::size_t>(d)])[f.face_index(d, i, j, k)]);
                   });
}

void unpack_owned(const CellBlock& block, ByteBuffer& in, GasFields& whole) {
  const Grid& g = whole.grid;
  const LatticeBox cells = owned_points(block, g.n, GasLattice::cells);
  for (auto* a : cell_scalars(whole))
    for_each_point(cells, [&](int i, int j, int k) { (*a)[g.index(i, j, k)] = in.get<double>(); });
  for (auto* a : cell_vectors(whole))
    for_each_point(cells, [&](int i, int j, int k) {
      for (int c = 0; c < 3; ++c) (*a)[g.index(i, j, k)][c] = in.get<double>();
    });
  const auto faces = face_arrays(whole);
  for (int d = 0; d < 3; ++d)
    for_each_point(owned_points(block, g.n, static_cast<GasLattice>(d)), [&](int i, int j, int k) {
      (*faces[static_cast<std::size_t>(d)])[whole.face_index(d, i, j, k)] = in.get<double>();
    });
}

}  // namespace

GasFields GasSolver::gathered_fields() const {
  if (!halo_) return fields_;
  ByteBuffer mine;
  pack_owned(fields_, mine);
  const std::vector<ByteBuffer> all = comm_.gather(mine);
  ByteBuffer joined;
  if (comm_.is_root()) {
    std::vector<std::byte> bytes;
    for (const ByteBuffer& b : all) bytes.insert(bytes.end(), b.data(), b.data() + b.size());
    joined.assign(bytes.data(), bytes.size());
  }
  comm_.broadcast(joined);
  GasFields whole(Grid(fields_.grid.n, fields_.grid.length));
  for (const CellBlock& block : decomposition_.cell_blocks()) unpack_owned(block, joined, whole);
  return whole;
}

void GasSolver::set_from_whole(const GasFields& whole) {
  const Grid& g = fields_.grid;
  if (whole.grid.n != g.n) throw std::logic_error("set_from_whole: fields of another grid");
  const LatticeBox cells = stored_points(g.stored, GasLattice::cells);
  const auto from_scalars = cell_scalars(whole);
  const auto to_scalars = cell_scalars(fields_);
  for (std::size_t a = 0; a < from_scalars.size(); ++a)
    for_each_point(cells, [&](int i, int j, int k) {
      (*to_scalars[a])[g.index(i, j, k)] = (*from_scalars[a])[whole.grid.index(i, j, k)];
    });
  const auto from_vectors = cell_vectors(whole);
  const auto to_vectors = cell_vectors(fields_);
  for (std::size_t a = 0; a < from_vectors.size(); ++a)
    for_each_point(cells, [&](int i, int j, int k) {
      (*to_vectors[a])[g.index(i, j, k)] = (*from_vectors[a])[whole.grid.index(i, j, k)];
    });
  const auto from_faces = face_arrays(whole);
  const auto to_faces = face_arrays(fields_);
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    for_each_point(stored_points(g.stored, static_cast<GasLattice>(d)), [&](int i, int j, int k) {
      (*to_faces[ud])[fields_.face_index(d, i, j, k)] =
          (*from_faces[ud])[whole.face_index(d, i, j, k)];
    });
  }
}

}  // namespace rodbed
