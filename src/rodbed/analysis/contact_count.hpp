// Rod-rod contacts recounted from the geometry of a frame: a pair touches when the distance
// between the two shaft segments is below the sum of the radii (delta_n > 0, docs/model.md
// section 3.1). Used where a frame carries no coordination numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "rodbed/analysis/rod_view.hpp"

namespace rodbed::analysis {

// Shortest distance between segments [a0, a1] and [b0, b1] (clamped closest points; parallel
// and degenerate segments included).
double segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

// Number of rods each rod overlaps (walls not counted).
std::vector<std::int32_t> count_contacts(const RodView& rods);

}  // namespace rodbed::analysis
