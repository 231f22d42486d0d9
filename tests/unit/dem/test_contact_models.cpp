// Every contact choice the case file may name (case/contact_models.hpp) builds the contact
// parameters, and an unknown one is refused naming its key and the valid names.
#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/dem/contact_params.hpp"

namespace rodbed {
namespace {

const std::vector<RodShape> kShapes{RodShape::make("rod", 1.5e-3, 6e-3, 1395.0)};

TEST(ContactModels, EveryRegisteredNameBuildsTheParameters) {
  for (const auto& model : contact_models()) {
    for (const auto& lever : tangential_levers()) {
      for (const auto& damping : flat_wall_dampings()) {
        ContactSpec spec;
        spec.model = model.name;
        spec.tangential_lever = lever.name;
        spec.flat_wall_damping = damping.name;
        const ContactParams cp = make_contact_params(spec, kShapes);
        EXPECT_GT(cp.between(0, 0).k_t, 0) << model.name << " " << lever.name;
        EXPECT_GT(cp.wall_flat[0].zeta_n, 0) << damping.name;
      }
    }
  }
}

TEST(ContactModels, UnknownContactModelNamesKeyAndValidNames) {
  ContactSpec spec;
  spec.model = "hertz_mindlin";
  try {
    (void)make_contact_params(spec, kShapes);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "contact.model");
    EXPECT_NE(std::string(e.what()).find(model_name_list(contact_models())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rodbed
