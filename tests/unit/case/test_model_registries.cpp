// The case file's model registries (case/*_models.hpp, case/coupling_presets.hpp): the schema's
// choice lists are the registries' names, every table is complete, and every preset names
// registered models and resolves to them on load.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/contact_models.hpp"
#include "rodbed/case/coupling_models.hpp"
#include "rodbed/case/coupling_presets.hpp"
#include "rodbed/case/gas_models.hpp"
#include "rodbed/case/schema.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

// Every choice key of the case file and the names its registry holds.
std::map<std::string, std::vector<std::string>> registry_names() {
  return {
      {"contact.model", model_names(contact_models())},
      {"contact.tangential_lever", model_names(tangential_levers())},
      {"contact.flat_wall_damping", model_names(flat_wall_dampings())},
      {"gas.wall_condition", model_names(wall_conditions())},
      {"gas.pressure_solver", model_names(pressure_methods())},
      {"gas.over_processes", model_names(gas_spreads())},
      {"coupling.preset", coupling_preset_names()},
      {"coupling.drag", model_names(drag_laws())},
      {"coupling.voidage", model_names(voidage_corrections())},
      {"coupling.di_felice_log", model_names(log_bases())},
      {"coupling.hoelzer_log", model_names(log_bases())},
      {"coupling.voidage_scaling", model_names(voidage_scalings())},
      {"coupling.lift", model_names(lift_models())},
      {"coupling.torque", model_names(torque_models())},
      {"coupling.rotational_torque", model_names(rotational_torques())},
      {"coupling.lift_torque_voidage", model_names(lift_torque_voidages())},
  };
}

TEST(ModelRegistries, SchemaChoicesAreTheRegistriesNames) {
  const auto registries = registry_names();
  std::set<std::string> choice_keys;
  for (const KeyDef& k : case_schema()) {
    if (k.kind != KeyKind::Choice) continue;
    choice_keys.insert(k.full_path());
    const auto it = registries.find(k.full_path());
    ASSERT_NE(it, registries.end()) << k.full_path() << " takes its choices from no registry";
    EXPECT_EQ(k.choices, it->second) << k.full_path();
    EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), format_value(k.default_value)),
              k.choices.end())
        << k.full_path() << ": the default is not a registered name";
  }
  for (const auto& [key, names] : registries)
    EXPECT_TRUE(choice_keys.count(key)) << key << " is not a choice key of the schema";
}

// Each table holds every enumerator 0 .. n-1 once, in order, under a name of its own.
template <class Id>
void expect_complete(ModelTable<Id> table, const char* what) {
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(table[i].id), i) << what << ": " << table[i].name;
    EXPECT_TRUE(names.insert(table[i].name).second) << what << ": " << table[i].name << " twice";
    EXPECT_FALSE(table[i].description.empty()) << what << ": " << table[i].name;
  }
}

TEST(ModelRegistries, EveryTableHoldsEachEnumeratorOnce) {
  expect_complete(contact_models(), "contact_models");
  expect_complete(tangential_levers(), "tangential_levers");
  expect_complete(flat_wall_dampings(), "flat_wall_dampings");
  expect_complete(wall_conditions(), "wall_conditions");
  expect_complete(pressure_methods(), "pressure_methods");
  expect_complete(gas_spreads(), "gas_spreads");
  expect_complete(drag_laws(), "drag_laws");
  expect_complete(log_bases(), "log_bases");
  expect_complete(voidage_corrections(), "voidage_corrections");
  expect_complete(voidage_scalings(), "voidage_scalings");
  expect_complete(lift_models(), "lift_models");
  expect_complete(torque_models(), "torque_models");
  expect_complete(rotational_torques(), "rotational_torques");
  expect_complete(lift_torque_voidages(), "lift_torque_voidages");
}

TEST(ModelRegistries, EachPresetResolvesToRegisteredModels) {
  ASSERT_FALSE(coupling_presets().empty());
  const std::string particles = "particles:\n  - {count: 10}\n";
  for (const CouplingPreset& p : coupling_presets()) {
    const std::string drag(model_name(drag_laws(), p.drag));
    const std::string voidage(model_name(voidage_corrections(), p.voidage));
    EXPECT_NE(drag, "?") << p.name;
    EXPECT_NE(voidage, "?") << p.name;
    EXPECT_EQ(find_coupling_preset(p.name), &p);
    const Case c =
        load_case_from_string(particles, "p.yaml", {"coupling.preset=" + std::string(p.name)});
    EXPECT_EQ(c.coupling.drag, drag) << p.name;
    EXPECT_EQ(c.coupling.voidage, voidage) << p.name;
  }
  EXPECT_EQ(find_coupling_preset(kCustomPreset), nullptr);
  EXPECT_EQ(coupling_preset_names().back(), kCustomPreset);
}

TEST(ModelRegistries, UnknownChoiceInACaseListsEveryValidName) {
  try {
    (void)load_case_from_string("coupling:\n  voidage: wen_yu\n", "v.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "v.yaml");
    EXPECT_EQ(e.key(), "coupling.voidage");
    EXPECT_NE(std::string(e.what()).find(model_name_list(voidage_corrections())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rodbed
