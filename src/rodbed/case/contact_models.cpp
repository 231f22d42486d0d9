#include "rodbed/case/contact_models.hpp"

#include <array>

namespace rodbed {

ModelTable<ContactModelId> contact_models() {
  static constexpr std::array<ModelEntry<ContactModelId>, 1> table{{
      {"linear_spring_dashpot", ContactModelId::linear_spring_dashpot,
       "linear springs and dashpots, normal and tangential, tuned to one contact time, with "
       "Coulomb and rolling friction (docs/model.md sections 3.2-3.3)"},
  }};
  return table;
}

ModelTable<TangentialLever> tangential_levers() {
  static constexpr std::array<ModelEntry<TangentialLever>, 2> table{{
      {"radius", TangentialLever::radius, "the rod radius (side contact)"},
      {"half_length", TangentialLever::half_length, "half the total length (tip contact)"},
  }};
  return table;
}

ModelTable<FlatWallDamping> flat_wall_dampings() {
  static constexpr std::array<ModelEntry<FlatWallDamping>, 2> table{{
      {"split", FlatWallDamping::split,
       "each end uses M_eff = m/2, so a flat drop rebounds with e_n"},
      {"per_end", FlatWallDamping::per_end, "each end uses M_eff = m"},
  }};
  return table;
}

}  // namespace rodbed
