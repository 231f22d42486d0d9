#include "rodbed/io/rod_snapshot.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/vtk_appended.hpp"

namespace rodbed {

std::string rod_snapshot_vtp(double time, const ParticleStore& store,
                             const std::vector<int>& coordination) {
  const std::size_t n = store.n_owned;
  if (n > store.size() || store.position.size() < n || store.axis.size() < n ||
      store.velocity.size() < n || store.omega.size() < n || store.shape.size() < n) {
    throw RunError(
        fmt::format("rod snapshot: particle store arrays are shorter than n_owned = {}", n));
  }
  if (!coordination.empty() && coordination.size() != n) {
    throw RunError(fmt::format("rod snapshot: {} coordination numbers for {} owned rods",
                               coordination.size(), n));
  }
  // Rows by ID: the DEM keeps its rods in cell order, which changes as they move (DemSystem),
  // so frames list the same rod in the same row whenever the set of rods is the same.
  std::vector<std::size_t> rows(n);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  const auto by_id = [&store](std::size_t a, std::size_t b) { return store.id[a] < store.id[b]; };
  if (!std::is_sorted(rows.begin(), rows.end(), by_id))
    std::stable_sort(rows.begin(), rows.end(), by_id);
  const auto in_rows = [&rows](const std::vector<Vec3>& v) {
    std::vector<double> out(3 * rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (int c = 0; c < 3; ++c) out[3 * r + c] = v[rows[r]][c];
    return out;
  };
  std::vector<std::int64_t> ids(n);
  std::vector<std::int32_t> shapes(n), coord(n, 0);
  std::vector<double> length(n), diameter(n), glyph_scale(3 * n);
  for (std::size_t row = 0; row < n; ++row) {
    const std::size_t i = rows[row];
    ids[row] = store.id[i];
    const std::int32_t s = store.shape[i];
    if (s < 0 || static_cast<std::size_t>(s) >= store.shapes.size()) {
      throw RunError(fmt::format("rod snapshot: rod {} has shape index {} but there are {} shapes",
                                 store.id[i], s, store.shapes.size()));
    }
    const RodShape& shape = store.shapes[static_cast<std::size_t>(s)];
    shapes[row] = s;
    if (!coordination.empty()) coord[row] = static_cast<std::int32_t>(coordination[i]);
    length[row] = shape.total_length();
    diameter[row] = 2.0 * shape.radius;
    // Per-axis size of a unit glyph aligned with x: length along the rod, diameter across.
    glyph_scale[3 * row] = length[row];
    glyph_scale[3 * row + 1] = diameter[row];
    glyph_scale[3 * row + 2] = diameter[row];
  }
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }

  VtkAppendedBlock block;
  std::string xml = vtk_file_header("PolyData");
  xml += " <PolyData>\n";
  xml +=
      "  <FieldData>\n   " + block.add("TimeValue", std::vector<double>{time}) + "  </FieldData>\n";
  xml += fmt::format(
      "  <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n",
      n, n);
  xml += "   <Points>\n    " + block.add("Points", in_rows(store.position), 3) + "   </Points>\n";
  xml += "   <PointData Scalars=\"coordination\" Vectors=\"velocity\">\n";
  xml += "    " + block.add("id", ids);
  xml += "    " + block.add("shape", shapes);
  xml += "    " + block.add("axis", in_rows(store.axis), 3);
  xml += "    " + block.add("velocity", in_rows(store.velocity), 3);
  xml += "    " + block.add("omega", in_rows(store.omega), 3);
  xml += "    " + block.add("coordination", coord);
  xml += "    " + block.add("length", length);
  xml += "    " + block.add("diameter", diameter);
  xml += "    " + block.add("glyph_scale", glyph_scale, 3);
  xml += "   </PointData>\n";
  xml += "   <Verts>\n    " + block.add("connectivity", connectivity);
  xml += "    " + block.add("offsets", offsets) + "   </Verts>\n";
  xml += "  </Piece>\n </PolyData>\n";
  xml += block.appended_data_element();
  xml += "</VTKFile>\n";
  return xml;
}

void write_rod_snapshot(const std::string& path, double time, const ParticleStore& store,
                        const std::vector<int>& coordination) {
  write_file_atomically(path, rod_snapshot_vtp(time, store, coordination));
}

}  // namespace rodbed
