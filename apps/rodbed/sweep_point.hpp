// What a sweep does with one velocity's folder. A point counts as done only for the resolved
// case it ran with (its OUT/U_x/case.yaml), compared key by key with what the sweep would run
// now. Keys that do not change the trajectory (threads and the snapshot and checkpoint output)
// may differ. A larger time.end extends a point from its checkpoint; any other change (a
// smaller time.end included) leaves the point's results standing for other settings, so the
// sweep refuses to mix them in (docs/faults.md, "Sweeps").
#pragma once

#include <filesystem>
#include <string>

#include "rodbed/case/case.hpp"

namespace rodbed::app {

enum class PointAction {
  start,       // nothing to keep: run from the packed bed
  resume,      // continue from the point's checkpoint (interrupted, or time.end extended)
  done,        // completed with these settings
  conflicting  // ran with other settings: see PointPlan::why
};

struct PointPlan {
  PointAction action = PointAction::start;
  std::string checkpoint;  // for resume
  std::string why;         // for conflicting: the differences, or why case.yaml is unreadable
};

// DIR's state against WANTED, the resolved case the sweep runs there.
PointPlan plan_point(const std::filesystem::path& dir, const Case& wanted);

// The packed bed in DIR (OUT/packed) is usable for WANTED when every key that shapes a packing
// (rods, contact, walls, packing, domain, gravity, seed, neighbour skin) is the same; returns
// the differences otherwise ("" when it is usable or DIR has no case.yaml).
std::string packed_bed_conflict(const std::filesystem::path& dir, const Case& wanted);

}  // namespace rodbed::app
