#include "rodbed/io/gas_snapshot.hpp"

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/vtk_appended.hpp"

namespace rodbed {

std::string gas_snapshot_vti(double time, const GasFields& gas) {
  const Grid& g = gas.grid;
  const std::size_t cells = g.cells();
  if (gas.voidage.size() != cells || gas.pressure.size() != cells ||
      gas.solids_velocity.size() != cells || gas.exchange_coefficient.size() != cells) {
    throw RunError(
        fmt::format("gas snapshot: cell arrays do not match the {} cells of the grid", cells));
  }
  std::vector<Vec3> velocity(cells);
  for (int k = 0; k < g.n[2]; ++k) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int i = 0; i < g.n[0]; ++i) velocity[g.index(i, j, k)] = gas.cell_velocity(i, j, k);
    }
  }
  const Vec3 h = g.spacing();
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", g.n[0], g.n[1], g.n[2]);

  VtkAppendedBlock block;
  std::string xml = vtk_file_header("ImageData");
  xml += fmt::format(" <ImageData WholeExtent=\"{}\" Origin=\"0 0 0\" Spacing=\"{} {} {}\">\n",
                     extent, exact_decimal(h[0]), exact_decimal(h[1]), exact_decimal(h[2]));
  xml += "  <FieldData>\n   " + block.add("TimeValue", std::vector<double>{time});
  // The box size exactly (Spacing is rounded to text), so a reader recovers the Grid.
  xml += "   " +
         block.add("GridLength", std::vector<double>{g.length[0], g.length[1], g.length[2]}, 3);
  xml += "  </FieldData>\n";
  xml += fmt::format("  <Piece Extent=\"{}\">\n", extent);
  xml += "   <PointData/>\n";
  xml += "   <CellData Scalars=\"voidage\" Vectors=\"gas_velocity\">\n";
  xml += "    " + block.add("voidage", gas.voidage);
  xml += "    " + block.add("gas_velocity", flatten(velocity, cells), 3);
  xml += "    " + block.add("pressure", gas.pressure);
  xml += "    " + block.add("solids_velocity", flatten(gas.solids_velocity, cells), 3);
  xml += "    " + block.add("exchange_coefficient", gas.exchange_coefficient);
  xml += "   </CellData>\n";
  xml += "  </Piece>\n </ImageData>\n";
  xml += block.appended_data_element();
  xml += "</VTKFile>\n";
  return xml;
}

void write_gas_snapshot(const std::string& path, double time, const GasFields& gas) {
  write_file_atomically(path, gas_snapshot_vti(time, gas));
}

}  // namespace rodbed
