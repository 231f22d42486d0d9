// The contact-law choices a case may make (contact.model, contact.tangential_lever,
// contact.flat_wall_damping): one registry per kind, each name written once. The schema takes
// its choice lists from these tables; dem/contact_params.cpp binds them to the contact law.
#pragma once

#include "rodbed/core/model_registry.hpp"

namespace rodbed {

enum class ContactModelId { linear_spring_dashpot };
// The lever arm l that fixes the constant tangential stiffness k_t.
enum class TangentialLever { radius, half_length };
// The mass each cap's dashpot sees when both caps of a rod touch one wall.
enum class FlatWallDamping { split, per_end };

ModelTable<ContactModelId> contact_models();       // contact.model
ModelTable<TangentialLever> tangential_levers();   // contact.tangential_lever
ModelTable<FlatWallDamping> flat_wall_dampings();  // contact.flat_wall_damping

}  // namespace rodbed
