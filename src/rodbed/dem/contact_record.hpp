// A contact's persistent state in a form independent of the engine's internal storage: what a
// checkpoint writes and reads back and what travels with a migrating rod. Particle-particle
// contacts name both global IDs (id_i < id_j); wall contacts name the rod, the wall index and
// which end (0: -L/2 cap, 1: +L/2 cap). The fields are written once, in RODBED_CONTACT_FIELDS:
// X(type, name, initial value); checkpoint datasets are /contacts/<name>.
#pragma once

#include <cstdint>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/field_value.hpp"

#ifdef RODBED_EXTRA_FIELDS_HEADER
#include RODBED_EXTRA_FIELDS_HEADER
#endif
#ifndef RODBED_EXTRA_CONTACT_FIELDS
#define RODBED_EXTRA_CONTACT_FIELDS(X)
#endif

// id_j is -1 and wall the wall index for a wall contact; tangential_displacement is the elastic
// tangential spring delta_t (m).
#define RODBED_CONTACT_FIELDS(X)                             \
  X(std::int64_t, id_i, 0)                                   \
  X(std::int64_t, id_j, -1)                                  \
  X(std::int32_t, wall, -1)                                  \
  X(std::int32_t, end, 0)                                    \
  X(Vec3, tangential_displacement, FieldValue<Vec3>::zero()) \
  RODBED_EXTRA_CONTACT_FIELDS(X)

namespace rodbed {

struct ContactRecord {
#define RODBED_DECLARE_CONTACT_FIELD(type, name, initial) type name = initial;
  RODBED_CONTACT_FIELDS(RODBED_DECLARE_CONTACT_FIELD)
#undef RODBED_DECLARE_CONTACT_FIELD

  // Calls visit(name, pointer to member) for every field of the list, in its order.
  template <class Visit>
  static void visit_members(Visit&& visit) {
#define RODBED_VISIT_CONTACT_FIELD(type, name, initial) visit(#name, &ContactRecord::name);
    RODBED_CONTACT_FIELDS(RODBED_VISIT_CONTACT_FIELD)
#undef RODBED_VISIT_CONTACT_FIELD
  }
};

}  // namespace rodbed
