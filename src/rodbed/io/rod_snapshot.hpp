// A rod snapshot as a VTK XML PolyData file (.vtp): one point per owned rod at its centre, one
// vertex cell per point, and per-rod point data (id, shape, axis, velocity, omega, coordination,
// length, diameter, glyph_scale), rows in ascending ID. Binary, raw appended, little endian,
// UInt64 headers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rodbed/dem/particles.hpp"

namespace rodbed {

// The file content for the owned rods of STORE at TIME. COORDINATION has one entry per owned
// rod, or is empty (written as zeros). Throws RunError when the sizes disagree.
[[nodiscard]] std::string rod_snapshot_vtp(double time, const ParticleStore& store,
                                           const std::vector<int>& coordination);

// Writes that content to PATH atomically.
void write_rod_snapshot(const std::string& path, double time, const ParticleStore& store,
                        const std::vector<int>& coordination);

}  // namespace rodbed
