// The particle store: rods as a structure of arrays with stable global IDs, and the shape table
// they index into. Owned rods occupy [0, n_owned); ghosts (periodic images, MPI neighbours)
// follow, so every consumer loops over owned rods and reads ghosts as neighbours only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/rod_fields.hpp"

namespace rodbed {

// A rod species: a spherocylinder of radius R and shaft length L (cap centres at +-L/2 along
// the body y axis). A sphere has L = 0.
struct RodShape {
  std::string name;
  double radius = 0;
  double shaft_length = 0;
  double density = 0;
  double volume = 0;
  double mass = 0;
  double axial_inertia = 0;       // about the rod axis (body y)
  double transverse_inertia = 0;  // about body x and z
  [[nodiscard]] double half_shaft() const { return 0.5 * shaft_length; }
  [[nodiscard]] double total_length() const { return shaft_length + 2.0 * radius; }
  static RodShape make(std::string name, double diameter, double total_length, double density);
};

struct ParticleStore {
  std::vector<RodShape> shapes;

#define RODBED_DECLARE_ROD_FIELD(type, name, uses) std::vector<type> name;
  RODBED_ROD_FIELDS(RODBED_DECLARE_ROD_FIELD)
#undef RODBED_DECLARE_ROD_FIELD

  std::size_t n_owned = 0;

  [[nodiscard]] std::size_t size() const {
    return id.size();
  }
  // Appends an owned rod (ghosts must be cleared first); returns its index.
  std::size_t add(std::int64_t gid, std::int32_t shape_index, const Vec3& pos, const Quat& q,
                  const Vec3& vel = Vec3::Zero(), const Vec3& w = Vec3::Zero());
  // Appends a rod whose every field is its zero (FieldValue); the caller fills it in.
  std::size_t add_zero();
  void clear();
  void reserve(std::size_t n);
  // Rods in a new order: the rod at index k becomes the one at order[k] (a permutation of
  // [0, size()); owned rods must stay in front). IDs move with their rods.
  void permute(const std::vector<std::uint32_t>& order);
  // Exchanges rods i and j in every field.
  void swap_rods(std::size_t i, std::size_t j);
  // Drops the rods from index n on (all fields).
  void truncate(std::size_t n);
  // Calls visit(name, array, uses) for every field of the list, in its order.
  template <class Visit>
  void visit_fields(Visit&& visit) {
#define RODBED_VISIT_ROD_FIELD(type, name, uses) visit(#name, name, static_cast<unsigned>(uses));
    RODBED_ROD_FIELDS(RODBED_VISIT_ROD_FIELD)
  }
  template <class Visit>
  void visit_fields(Visit&& visit) const {
    RODBED_ROD_FIELDS(RODBED_VISIT_ROD_FIELD)
#undef RODBED_VISIT_ROD_FIELD
  }
  // Recomputes axis[i] from orientation[i].
  void update_axis(std::size_t i) {
    axis[i] = orientation[i] * Vec3::UnitY();
  }
};

}  // namespace rodbed
