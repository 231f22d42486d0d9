#include "rodbed/case/coupling_presets.hpp"

#include <array>

#include <fmt/format.h>

namespace rodbed {

std::span<const CouplingPreset> coupling_presets() {
  static constexpr std::array<CouplingPreset, 3> table{{
      {"HDF", DragLawId::hoelzer_sommerfeld, VoidageId::di_felice_ergun},
      {"STE", DragLawId::sanjeevi, VoidageId::tenneti},
      {"STA", DragLawId::sanjeevi, VoidageId::tang},
  }};
  return table;
}

std::vector<std::string> coupling_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : coupling_presets()) names.emplace_back(p.name);
  names.emplace_back(kCustomPreset);
  return names;
}

const CouplingPreset* find_coupling_preset(std::string_view name) {
  for (const auto& p : coupling_presets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string describe_coupling_presets() {
  std::string text;
  for (const auto& p : coupling_presets())
    text +=
        fmt::format("{}{} = {} + {}", text.empty() ? "" : ", ", p.name,
                    model_name(drag_laws(), p.drag), model_name(voidage_corrections(), p.voidage));
  return text;
}

}  // namespace rodbed
