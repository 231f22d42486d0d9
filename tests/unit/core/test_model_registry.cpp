// The generic registry (core/model_registry.hpp): lookups by name and by enumerator, and an
// unknown name's error, which must name the file and the key and list every valid name.
#include <gtest/gtest.h>

#include <array>

#include "rodbed/core/model_registry.hpp"

namespace rodbed {
namespace {

enum class Fruit { apple, pear, quince };

ModelTable<Fruit> fruits() {
  static constexpr std::array<ModelEntry<Fruit>, 3> table{{
      {"apple", Fruit::apple, "round"},
      {"pear", Fruit::pear, "pear-shaped"},
      {"quince", Fruit::quince, "hard"},
  }};
  return table;
}

TEST(ModelRegistry, FindsEachEnumeratorByItsName) {
  for (const auto& e : fruits()) {
    EXPECT_EQ(find_model(fruits(), e.name, "fruit"), e.id);
    EXPECT_EQ(model_name(fruits(), e.id), e.name);
  }
  EXPECT_EQ(model_name(fruits(), static_cast<Fruit>(7)), "?");
}

TEST(ModelRegistry, NamesComeInTableOrder) {
  EXPECT_EQ(model_names(fruits()), (std::vector<std::string>{"apple", "pear", "quince"}));
  EXPECT_EQ(model_name_list(fruits()), "apple, pear, quince");
}

TEST(ModelRegistry, UnknownNameNamesFileKeyAndEveryValidName) {
  try {
    (void)find_model(fruits(), "plum", "basket.fruit", "case.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "case.yaml");
    EXPECT_EQ(e.key(), "basket.fruit");
    EXPECT_STREQ(e.what(),
                 "case.yaml: basket.fruit: unknown name 'plum'; valid: apple, pear, quince");
  }
}

TEST(ModelRegistry, WithoutAFileTheMessageStartsWithTheKey) {
  try {
    (void)find_model(fruits(), "Apple", "basket.fruit");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "basket.fruit: unknown name 'Apple'; valid: apple, pear, quince");
  }
}

}  // namespace
}  // namespace rodbed
