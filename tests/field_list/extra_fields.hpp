// Fields that test_field_list adds to the particle store and to the contact records, one line
// each, as a new model would (rod_fields.hpp, contact_record.hpp): a travelling, checkpointed
// scalar, a ghost-only vector, and a contact scalar with a non-zero initial value.
#pragma once

#define RODBED_EXTRA_ROD_FIELDS(X)                      \
  X(double, test_temperature, kTravels | kCheckpointed) \
  X(Vec3, test_ghost_tag, kGhost)
#define RODBED_EXTRA_CONTACT_FIELDS(X) X(double, test_contact_age, -2.5)
