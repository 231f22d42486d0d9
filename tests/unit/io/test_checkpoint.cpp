// Checkpoints: every array comes back bit for bit (also as seen by h5py), and files that are
// missing or not checkpoints are refused naming the file.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace rodbed {
namespace {

using test::ScratchDir;

// Bitwise equality, so that -0.0 != 0.0 and NaN payloads count.
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_bits(a[i], b[i])) return false;
  }
  return true;
}

CheckpointMeta sample_meta() {
  CheckpointMeta m;
  m.time = 0.1 + 0.2;  // not a short decimal
  m.dem_steps = 123456789012LL;
  m.gas_steps = 4321;
  m.rng_state = "1234 5678 91011 and more state words";
  m.case_yaml = "name: test\nbed:\n  width: 0.2  # a comment\n";
  m.extra_real["next_snapshot_time"] = 0.35;
  m.extra_integer["inserted"] = 4000;
  m.extra_text["phase"] = "pouring";
  return m;
}

void expect_stores_equal(const ParticleStore& a, const ParticleStore& b) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t s = 0; s < a.shapes.size(); ++s) {
    EXPECT_EQ(a.shapes[s].name, b.shapes[s].name);
    EXPECT_TRUE(same_bits(a.shapes[s].radius, b.shapes[s].radius));
    EXPECT_TRUE(same_bits(a.shapes[s].shaft_length, b.shapes[s].shaft_length));
    EXPECT_TRUE(same_bits(a.shapes[s].density, b.shapes[s].density));
    EXPECT_TRUE(same_bits(a.shapes[s].volume, b.shapes[s].volume));
    EXPECT_TRUE(same_bits(a.shapes[s].mass, b.shapes[s].mass));
    EXPECT_TRUE(same_bits(a.shapes[s].axial_inertia, b.shapes[s].axial_inertia));
    EXPECT_TRUE(same_bits(a.shapes[s].transverse_inertia, b.shapes[s].transverse_inertia));
  }
  EXPECT_EQ(a.n_owned, b.n_owned);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_TRUE(same_bits(a.position, b.position));
  ASSERT_EQ(a.orientation.size(), b.orientation.size());
  for (std::size_t i = 0; i < a.orientation.size(); ++i) {
    EXPECT_TRUE(same_bits(a.orientation[i].w(), b.orientation[i].w()));
    EXPECT_TRUE(same_bits(a.orientation[i].vec(), b.orientation[i].vec()));
  }
  EXPECT_TRUE(same_bits(a.axis, b.axis));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  EXPECT_TRUE(same_bits(a.force, b.force));
  EXPECT_TRUE(same_bits(a.torque, b.torque));
  EXPECT_TRUE(same_bits(a.fluid_force, b.fluid_force));
  EXPECT_TRUE(same_bits(a.fluid_torque, b.fluid_torque));
}

TEST(Checkpoint, RoundTripIsBitExact) {
  const ScratchDir dir;
  const ParticleStore p = test::sample_store();
  const GasFields gas = test::sample_gas();
  const auto contacts = test::sample_contacts();
  const CheckpointMeta meta = sample_meta();
  const std::string path = dir.file("restart.h5");
  write_checkpoint(path, p, contacts, &gas, meta);

  const Checkpoint c = read_checkpoint(path);
  EXPECT_TRUE(same_bits(c.meta.time, meta.time));
  EXPECT_EQ(c.meta.dem_steps, meta.dem_steps);
  EXPECT_EQ(c.meta.gas_steps, meta.gas_steps);
  EXPECT_EQ(c.meta.rng_state, meta.rng_state);
  EXPECT_EQ(c.meta.case_yaml, meta.case_yaml);
  EXPECT_EQ(c.meta.rodbed_version, kVersion);
  EXPECT_EQ(c.meta.extra_real, meta.extra_real);
  EXPECT_EQ(c.meta.extra_integer, meta.extra_integer);
  EXPECT_EQ(c.meta.extra_text, meta.extra_text);
  expect_stores_equal(c.particles, p);

  ASSERT_EQ(c.contacts.size(), contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    EXPECT_EQ(c.contacts[i].id_i, contacts[i].id_i);
    EXPECT_EQ(c.contacts[i].id_j, contacts[i].id_j);
    EXPECT_EQ(c.contacts[i].wall, contacts[i].wall);
    EXPECT_EQ(c.contacts[i].end, contacts[i].end);
    EXPECT_TRUE(
        same_bits(c.contacts[i].tangential_displacement, contacts[i].tangential_displacement));
  }

  ASSERT_TRUE(c.gas.has_value());
  const GasFields& g = *c.gas;
  EXPECT_EQ(g.grid.n, gas.grid.n);
  EXPECT_TRUE(same_bits(g.grid.length, gas.grid.length));
  EXPECT_TRUE(same_bits(g.u, gas.u));
  EXPECT_TRUE(same_bits(g.v, gas.v));
  EXPECT_TRUE(same_bits(g.w, gas.w));
  EXPECT_TRUE(same_bits(g.pressure, gas.pressure));
  EXPECT_TRUE(same_bits(g.voidage, gas.voidage));
  EXPECT_TRUE(same_bits(g.voidage_old, gas.voidage_old));
  EXPECT_TRUE(same_bits(g.exchange_coefficient, gas.exchange_coefficient));
  EXPECT_TRUE(same_bits(g.solids_velocity, gas.solids_velocity));
  EXPECT_TRUE(same_bits(g.explicit_source, gas.explicit_source));
}

TEST(Checkpoint, WithoutGasOrContactsOrRods) {
  const ScratchDir dir;
  ParticleStore empty;
  empty.shapes.push_back(RodShape::make("rod", 0.002, 0.008, 2500.0));
  write_checkpoint(dir.file("c.h5"), empty, {}, nullptr, CheckpointMeta{});
  const Checkpoint c = read_checkpoint(dir.file("c.h5"));
  EXPECT_FALSE(c.gas.has_value());
  EXPECT_EQ(c.particles.size(), 0u);
  EXPECT_EQ(c.particles.shapes.size(), 1u);
  EXPECT_TRUE(c.contacts.empty());
  EXPECT_TRUE(c.meta.rng_state.empty());
}

TEST(Checkpoint, H5pyReadsTheSameValues) {
  const ScratchDir dir;
  const ParticleStore p = test::sample_store();
  const GasFields gas = test::sample_gas();
  const auto contacts = test::sample_contacts();
  const CheckpointMeta meta = sample_meta();
  write_checkpoint(dir.file("c.h5"), p, contacts, &gas, meta);

  nlohmann::json e{{"time", meta.time},
                   {"dem_steps", meta.dem_steps},
                   {"gas_steps", meta.gas_steps},
                   {"rng_state", meta.rng_state},
                   {"id", p.id},
                   {"n_owned", p.n_owned},
                   {"voidage", gas.voidage},
                   {"cells", gas.grid.n}};
  for (std::size_t i = 0; i < p.size(); ++i) {
    e["position"].push_back({p.position[i].x(), p.position[i].y(), p.position[i].z()});
    const Quat& q = p.orientation[i];
    e["orientation_wxyz"].push_back({q.w(), q.x(), q.y(), q.z()});
  }
  for (const auto& c : contacts) {
    e["contact_id_i"].push_back(c.id_i);
    e["contact_id_j"].push_back(c.id_j);
    const Vec3& d = c.tangential_displacement;
    e["contact_delta"].push_back({d.x(), d.y(), d.z()});
  }
  std::ofstream(dir.file("expected.json")) << e.dump();
  EXPECT_EQ(
      test::run_reader("check_checkpoint.py", dir.file("c.h5") + " " + dir.file("expected.json")),
      0);
}

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, RefusesMissingForeignAndOtherFiles) {
  const ScratchDir dir;
  const std::string missing = dir.file("missing.h5");
  EXPECT_NE(input_error_of([&] { (void)read_checkpoint(missing); }).find(missing),
            std::string::npos);

  const std::string text = dir.file("text.h5");
  std::ofstream(text) << "this is not HDF5\n";
  const std::string why = input_error_of([&] { (void)read_checkpoint(text); });
  EXPECT_NE(why.find(text), std::string::npos);
  EXPECT_NE(why.find("not an HDF5 file"), std::string::npos);

  // An HDF5 file of another program: no /format dataset.
  const std::string foreign = dir.file("foreign.h5");
  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  const std::string why2 = input_error_of([&] { (void)read_checkpoint(foreign); });
  EXPECT_NE(why2.find("not a rodbed checkpoint"), std::string::npos) << why2;
}

TEST(Checkpoint, TruncatedFileIsRefusedNotMisread) {
  const ScratchDir dir;
  const std::string path = dir.file("c.h5");
  const GasFields gas = test::sample_gas();
  write_checkpoint(path, test::sample_store(), test::sample_contacts(), &gas, sample_meta());
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  try {
    (void)read_checkpoint(path);
    FAIL() << "a truncated checkpoint was read";
  } catch (const std::runtime_error& e) {  // InputError or RunError, naming the file
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, InconsistentStoreIsARunErrorNamingTheFile) {
  const ScratchDir dir;
  ParticleStore p = test::sample_store();
  p.velocity.pop_back();
  try {
    write_checkpoint(dir.file("c.h5"), p, {}, nullptr, CheckpointMeta{});
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("c.h5"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos);
  }
}

}  // namespace
}  // namespace rodbed
