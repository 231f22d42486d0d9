// The paper's drag combinations (coupling.preset): a table of preset name -> drag law and
// voidage correction, written in the enumerators of case/coupling_models.hpp.
//
// The table sits in the case layer, not in coupling/, because the loader resolves a preset
// into coupling.drag and coupling.voidage while it reads the file (so that a conflicting
// coupling.drag is refused naming its key, and the resolved case shows the models in use), and
// the case layer lies below coupling/. It is data only: coupling/ binds the models it names.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rodbed/case/coupling_models.hpp"

namespace rodbed {

struct CouplingPreset {
  std::string_view name;
  DragLawId drag;
  VoidageId voidage;
};

std::span<const CouplingPreset> coupling_presets();

// The preset that leaves coupling.drag and coupling.voidage to the case file.
inline constexpr std::string_view kCustomPreset = "custom";

// The values coupling.preset may take: every preset's name, then custom.
std::vector<std::string> coupling_preset_names();

// The preset of that name; nullptr for custom (or a name no preset has).
const CouplingPreset* find_coupling_preset(std::string_view name);

// "HDF = hoelzer_sommerfeld + di_felice_ergun, ...": what each preset selects, for the docs.
std::string describe_coupling_presets();

}  // namespace rodbed
