// The rod-rod passes of the contact loop, after the classifying pass (pair_classify.hpp): the
// contact law (contact_law.hpp) for the pairs found touching, and the share of the pairs whose
// gap may close within the step, each pair's frame built once (contact_frame.hpp), the forces
// and torques added to one thread's buffers. With AVX2 four touching pairs go at once; a group
// with intersecting shafts (no normal from the closest points) goes through the scalar law, as
// do the last count % 4.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/body_records.hpp"
#include "rodbed/dem/contact_params.hpp"

namespace rodbed {

struct PairBatch {
  const BodyGeometry* geom = nullptr;      // by slot
  const BodyMotion* motion = nullptr;      // by slot
  const std::int32_t* shape = nullptr;     // by slot
  const std::uint32_t* owner = nullptr;    // slot of rod i of pair k
  const std::uint32_t* partner = nullptr;  // slot of rod j of pair k
  const double* t_i = nullptr;             // closest-point parameters of pair k at [k - first_pair]
  const double* t_j = nullptr;
  std::uint32_t first_pair = 0;
  Vec3* history = nullptr;             // tangential spring of pair k (touching pairs only)
  const PairParams* params = nullptr;  // [shape_i * n_shapes + shape_j]
  std::size_t n_shapes = 1;
  bool clip_normal = false;
  double dt = 0;
};

// Forces and torques by slot, and the largest overlaps seen.
struct ForceSums {
  Vec3* force = nullptr;
  Vec3* torque = nullptr;
  double max_overlap = 0;           // (m)
  double max_overlap_fraction = 0;  // overlap / the smaller diameter
};

// The pairs pairs[0..count) (indices k), in that order. UpdateHistory: write the tangential
// springs back (false for the initial force evaluation of a run).
template <bool UpdateHistory>
void touching_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                          ForceSums& out);

// One pair at a time: the reference of the tests and the path of builds without AVX2.
template <bool UpdateHistory>
void touching_pair_forces_scalar(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                                 ForceSums& out);

// A near pair's share, computed while its rods' records are in cache and added to the sums
// later (add_near_forces), after all touching pairs, so each rod's sum keeps its order.
struct NearForce {
  std::uint32_t i = 0, j = 0;                           // slots
  Vec3 force_i = Vec3::Zero();                          // on i (minus it on j)
  Vec3 lever_i = Vec3::Zero(), lever_j = Vec3::Zero();  // centre to contact point
};

// The pairs pairs[0..count) with a gap that may close within half a step (near_contact_force):
// normal force only, no history. Writes those with a force (most have none) to out in pair
// order and returns how many.
std::size_t near_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                             NearForce* out);
// One pair at a time: the reference of the tests and the path of builds without AVX2.
std::size_t near_pair_forces_scalar(const PairBatch& in, const std::uint32_t* pairs,
                                    std::size_t count, NearForce* out);

void add_near_forces(const NearForce* near, std::size_t count, ForceSums& out);

}  // namespace rodbed
