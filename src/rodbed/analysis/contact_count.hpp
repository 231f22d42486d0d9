// Rod-rod contacts recounted from the geometry of a frame, with the DEM's own search: its
// neighbour list built with zero skin holds exactly the pairs whose shafts are closer than
// R_i + R_j (delta_n > 0, docs/model.md section 3.1), found by the closest-point routine and the
// comparison the contact loop uses, so parallel shafts and tip-tip contacts count as the DEM
// counts them. Used where a frame carries no coordination numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

struct RodPair {
  std::uint32_t i = 0, j = 0;  // indices into the view, i < j
  bool operator==(const RodPair&) const = default;
};

// The touching pairs (walls not counted), sorted by i, then j.
std::vector<RodPair> touching_pairs(const RodView& rods);

// Number of rods each rod overlaps (walls not counted).
std::vector<std::int32_t> count_contacts(const RodView& rods);

}  // namespace rodbed::analysis
