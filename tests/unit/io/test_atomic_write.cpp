// Atomic replacement: a write goes through PATH.tmp; a leftover temporary never replaces a good
// file, and a write that fails keeps the previous file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace rodbed {
namespace {

using test::ScratchDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicWrite, ReplacesContentAndLeavesNoTemporary) {
  const ScratchDir dir;
  const std::string path = dir.file("a.txt");
  write_file_atomically(path, "first");
  write_file_atomically(path, std::string("second\0binary", 13));
  EXPECT_EQ(slurp(path), std::string("second\0binary", 13));
  EXPECT_FALSE(std::filesystem::exists(temporary_path_for(path)));
}

TEST(AtomicWrite, FailedWriteKeepsTheOldFile) {
  const ScratchDir dir;
  const std::string path = dir.file("a.txt");
  write_file_atomically(path, "good");
  // The temporary cannot be created where a directory of that name stands.
  std::filesystem::create_directory(temporary_path_for(path));
  EXPECT_THROW(write_file_atomically(path, "bad"), RunError);
  EXPECT_EQ(slurp(path), "good");
}

TEST(AtomicWrite, CheckpointLeftoverTemporaryIsNeverRead) {
  const ScratchDir dir;
  const std::string path = dir.file("restart.h5");
  CheckpointMeta meta;
  meta.time = 1.5;
  write_checkpoint(path, test::sample_store(), {}, nullptr, meta);
  // A crash during a later write leaves a partial temporary behind.
  std::ofstream(temporary_path_for(path)) << "partial garbage";
  EXPECT_EQ(read_checkpoint(path).meta.time, 1.5);
  // The next write goes through regardless and replaces both.
  meta.time = 2.5;
  write_checkpoint(path, test::sample_store(), {}, nullptr, meta);
  EXPECT_EQ(read_checkpoint(path).meta.time, 2.5);
  EXPECT_FALSE(std::filesystem::exists(temporary_path_for(path)));
}

TEST(AtomicWrite, FailedCheckpointKeepsTheOldOneAndRemovesItsTemporary) {
  const ScratchDir dir;
  const std::string path = dir.file("restart.h5");
  CheckpointMeta meta;
  meta.time = 1.5;
  write_checkpoint(path, test::sample_store(), {}, nullptr, meta);
  ParticleStore broken = test::sample_store();
  broken.omega.pop_back();  // found only after the file was opened and half written
  meta.time = 9.0;
  EXPECT_THROW(write_checkpoint(path, broken, {}, nullptr, meta), RunError);
  EXPECT_EQ(read_checkpoint(path).meta.time, 1.5);
  EXPECT_FALSE(std::filesystem::exists(temporary_path_for(path)));
}

TEST(AtomicWrite, EnsureDirectoryCreatesParentsAndRefusesAFile) {
  const ScratchDir dir;
  ensure_directory(dir.file("a/b/c"));
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("a/b/c")));
  std::ofstream(dir.file("f")) << "x";
  EXPECT_THROW(ensure_directory(dir.file("f")), RunError);
}

}  // namespace
}  // namespace rodbed
