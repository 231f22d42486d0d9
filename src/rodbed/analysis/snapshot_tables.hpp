// One frame as tables for the Fig. 12 picture of Mahajan et al. (2018): the rods (drawn as
// segments coloured by their vertical velocity) next to the depth-averaged void fraction.
#pragma once

#include <string>
#include <vector>

#include "rodbed/cfd/grid.hpp"
#include "rodbed/io/rod_frame.hpp"

namespace rodbed::analysis {

// The depth (y) average of a cell field on GRID: nx * nz values, x fastest.
std::vector<double> depth_average(const std::vector<double>& field, const Grid& grid);

// Writes DIR/snapshot_rods.csv, DIR/snapshot_voidage.csv and DIR/snapshot_info.csv (time and
// where the voidage came from: "gas" snapshot or recomputed from the "rods").
void write_snapshot_tables(const std::string& dir, const RodFrame& frame, const Grid& grid,
                           const std::vector<double>& voidage, const std::string& voidage_source);

}  // namespace rodbed::analysis
