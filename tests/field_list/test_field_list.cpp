// The particle store's field list: two fields added in one line each (extra_fields.hpp, compiled
// into this test's own copy of the DEM and checkpoint code) must survive everything the store
// does to rods — add, permute, swap, truncate, the DEM's reordering at neighbour-list rebuilds,
// a checkpoint and the restart from it, and the packing of a rod for migration — with no other
// change to the code.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/dem/rod_pack.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "unit/dem/dem_test_support.hpp"

namespace rodbed {
namespace {

#ifndef RODBED_EXTRA_FIELDS_HEADER
#error "test_field_list is built with RODBED_EXTRA_FIELDS_HEADER (tests/CMakeLists.txt)"
#endif

double temperature_of(std::int64_t id) {
  return 300.0 + 0.125 * static_cast<double>(id);
}

// Scalar by scalar, doubles by their bit patterns (so -0.0 differs from 0.0 and NaNs compare).
template <class T>
bool same_bits(const T& a, const T& b) {
  using Value = FieldValue<T>;
  typename Value::Scalar sa[Value::kScalars];
  typename Value::Scalar sb[Value::kScalars];
  Value::to_scalars(a, sa);
  Value::to_scalars(b, sb);
  for (std::size_t k = 0; k < Value::kScalars; ++k) {
    if constexpr (std::is_floating_point_v<typename Value::Scalar>) {
      if (std::bit_cast<std::uint64_t>(sa[k]) != std::bit_cast<std::uint64_t>(sb[k])) return false;
    } else if (sa[k] != sb[k]) {
      return false;
    }
  }
  return true;
}

ParticleStore five_rods() {
  ParticleStore ps;
  ps.shapes.push_back(RodShape::make("rod", 0.003, 0.012, 1000.0));
  for (int k = 0; k < 5; ++k) {
    const std::size_t i = ps.add(10 + k, 0, Vec3(0.01 * k, 0.002, 0.03), Quat::Identity(),
                                 Vec3(0.1 * k, 0, 0), Vec3(0, 0, k));
    EXPECT_EQ(ps.test_temperature[i], 0.0);  // a new rod's every field starts at its zero
    EXPECT_EQ(ps.test_ghost_tag[i], Vec3::Zero());
    ps.test_temperature[i] = temperature_of(ps.id[i]);
    ps.test_ghost_tag[i] = Vec3(k, -k, 0.5);
  }
  return ps;
}

TEST(FieldList, AddedFieldFollowsItsRodThroughPermuteSwapAndTruncate) {
  ParticleStore ps = five_rods();
  ASSERT_EQ(ps.test_temperature.size(), 5u);
  ps.permute({3, 0, 4, 1, 2});
  ps.swap_rods(0, 4);
  for (std::size_t i = 0; i < ps.size(); ++i)
    EXPECT_EQ(ps.test_temperature[i], temperature_of(ps.id[i])) << i;
  EXPECT_EQ(ps.id[0], 12);
  EXPECT_EQ(ps.test_ghost_tag[0], Vec3(2, -2, 0.5));
  ps.truncate(3);
  EXPECT_EQ(ps.test_temperature.size(), 3u);
  EXPECT_EQ(ps.test_ghost_tag.size(), 3u);
  EXPECT_EQ(ps.n_owned, 3u);
  ps.clear();
  EXPECT_TRUE(ps.test_temperature.empty());
}

// The DEM stores its rods in cell order at its rebuilds (DemSystem, store_rods_in_slot_order):
// the added field is moved with the rods without the DEM knowing it exists.
TEST(FieldList, AddedFieldFollowsItsRodThroughTheDemsReordering) {
  Case c = test::dense_box(300, 1);
  c.packing.insert_velocity = 1.5;
  DemSystem dem(c);
  insert_on_lattice(dem, c, 3);
  dem.set_gravity(Vec3(0, 0, -9.81));
  ParticleStore& ps = dem.particles();
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
  ps.permute(order);  // so that the first rebuild has to reorder
  for (std::size_t i = 0; i < ps.size(); ++i) ps.test_temperature[i] = temperature_of(ps.id[i]);
  dem.set_spatial_order(true);
  for (int s = 0; s < 2000; ++s) dem.step(5e-6);
  ASSERT_GT(dem.reorders(), 0u);
  for (std::size_t i = 0; i < ps.size(); ++i)
    ASSERT_EQ(ps.test_temperature[i], temperature_of(ps.id[i])) << "row " << i;
}

// Checkpointed fields read back bit for bit; a field not marked kCheckpointed reads back as
// its zero; the contact records' added field is written and read like the others; a DEM
// continued from the file carries the field on.
TEST(FieldList, AddedFieldsSurviveACheckpointAndTheRestartFromIt) {
  Case c = test::dense_box(200, 1);
  c.packing.insert_velocity = 1.5;  // so that the rods land and touch within the steps below
  DemSystem dem(c);
  insert_on_lattice(dem, c, 2);
  dem.set_gravity(Vec3(0, 0, -9.81));
  for (int s = 0; s < 6000; ++s) dem.step(5e-6);
  ParticleStore& ps = dem.particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.test_temperature[i] = temperature_of(ps.id[i]) / 3.0;  // not a short binary fraction
    ps.test_ghost_tag[i] = Vec3(1, 2, 3);
  }
  auto contacts = dem.export_contacts();
  ASSERT_GT(contacts.size(), 50u);  // pairs and wall contacts, with springs
  for (const auto& r : contacts) ASSERT_EQ(r.test_contact_age, -2.5);  // the list's initial
  for (std::size_t k = 0; k < contacts.size(); ++k)
    contacts[k].test_contact_age = 0.1 * static_cast<double>(k);

  const auto path = std::filesystem::temp_directory_path() / "rodbed_test_field_list.h5";
  write_checkpoint(path.string(), ps, contacts, nullptr, CheckpointMeta{});
  const Checkpoint cp = read_checkpoint(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(cp.particles.size(), ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_TRUE(same_bits(cp.particles.test_temperature[i], ps.test_temperature[i])) << i;
    EXPECT_EQ(cp.particles.test_ghost_tag[i], Vec3::Zero()) << i;
  }
  ASSERT_EQ(cp.contacts.size(), contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    EXPECT_TRUE(same_bits(cp.contacts[k].test_contact_age, 0.1 * static_cast<double>(k))) << k;

  DemSystem restarted(c);
  restarted.particles() = cp.particles;
  restarted.import_contacts(cp.contacts);
  restarted.set_gravity(Vec3(0, 0, -9.81));
  restarted.set_spatial_order(true);
  for (int s = 0; s < 500; ++s) restarted.step(5e-6);
  const ParticleStore& after = restarted.particles();
  for (std::size_t i = 0; i < after.size(); ++i)
    ASSERT_EQ(after.test_temperature[i], temperature_of(after.id[i]) / 3.0) << i;
}

// Every field bit for bit through the bytes of a migrating rod (kTravels) or of a ghost
// (kGhost); the fields the message leaves out arrive as their zero. The message sizes are
// counted by hand from the list: a field that stopped travelling would change them.
TEST(FieldList, PackedRodsAndContactsUnpackToTheSameBits) {
  ParticleStore ps = five_rods();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.force[i] = Vec3(1.0 / 3.0, -2.0 / 7.0, 1e-300);
    ps.fluid_torque[i] = Vec3(4.9e-324, 0, -1);
  }
  for (const unsigned use : {unsigned{kTravels}, unsigned{kGhost}}) {
    ByteBuffer message;
    for (std::size_t i = 0; i < ps.size(); ++i) pack_rod(ps, i, message, use);
    // id 8 + shape 4 + position, axis, velocity, omega 4 x 24 + orientation 32 = 140 bytes,
    // then force, torque, fluid_force, fluid_torque 4 x 24 + test_temperature 8 (travelling) or
    // test_ghost_tag 24 (ghost).
    const std::size_t per_rod = use == kTravels ? 140 + 96 + 8 : 140 + 24;
    EXPECT_EQ(message.size(), ps.size() * per_rod);
    EXPECT_EQ(packed_rod_bytes(use), per_rod);  // what rodbed decompose counts per ghost
    ParticleStore out;
    out.shapes = ps.shapes;
    for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(unpack_rod(message, out, use), i);
    EXPECT_TRUE(message.fully_read());
    ps.visit_fields([&](const char* name, const auto& field, unsigned uses) {
      const bool sent = (uses & use) != 0;
      out.visit_fields([&](const char* other, const auto& got, unsigned) {
        if constexpr (std::is_same_v<decltype(got), decltype(field)>) {
          if (std::strcmp(name, other) != 0) return;
          using T = typename std::decay_t<decltype(field)>::value_type;
          for (std::size_t i = 0; i < ps.size(); ++i) {
            EXPECT_TRUE(same_bits(got[i], sent ? field[i] : FieldValue<T>::zero()))
                << name << " of rod " << i << (sent ? " (sent)" : " (not sent)");
          }
        }
      });
    });
    EXPECT_THROW((void)message.get<double>(), std::out_of_range);
  }

  ContactRecord wall_contact;
  EXPECT_EQ(wall_contact.id_j, -1);
  EXPECT_EQ(wall_contact.test_contact_age, -2.5);
  wall_contact.id_i = 7;
  wall_contact.wall = 3;
  wall_contact.end = 1;
  wall_contact.tangential_displacement = Vec3(1e-7, -2e-8, 1.0 / 3.0);
  wall_contact.test_contact_age = 0.7;
  ByteBuffer message;
  pack_contact(wall_contact, message);
  EXPECT_EQ(message.size(), 8u + 8u + 4u + 4u + 24u + 8u);
  const ContactRecord back = unpack_contact(message);
  EXPECT_TRUE(message.fully_read());
  EXPECT_EQ(back.id_i, 7);
  EXPECT_EQ(back.id_j, -1);
  EXPECT_EQ(back.wall, 3);
  EXPECT_EQ(back.end, 1);
  EXPECT_TRUE(same_bits(back.tangential_displacement, wall_contact.tangential_displacement));
  EXPECT_EQ(back.test_contact_age, 0.7);
}

}  // namespace
}  // namespace rodbed
