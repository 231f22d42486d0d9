// Communicator::together: a failure found by one process alone stops every process at the same
// point, with that process's message and kind, and leaves them in step for the next collective.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rodbed/core/error.hpp"
#include "rodbed/parallel/communicator.hpp"

namespace rodbed {
namespace {

TEST(Together, AFailureOnOneProcessIsThrownOnEvery) {
  const Communicator comm = Communicator::world();
  const int last = comm.size() - 1;
  int ran = 0;
  try {
    comm.together([&] {
      ++ran;
      if (comm.rank() == last) throw RunError("rod 42 left block " + std::to_string(last));
    });
    ADD_FAILURE() << "no process threw";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()), "rod 42 left block " + std::to_string(last));
  }
  EXPECT_EQ(ran, 1);  // the function ran on every process, once
  EXPECT_EQ(comm.sum(std::size_t{1}), static_cast<std::size_t>(comm.size()));
}

TEST(Together, TheLowestFailingProcessSpeaksAndTheKindIsKept) {
  const Communicator comm = Communicator::world();
  try {
    comm.together([&] {
      if (comm.rank() >= comm.size() / 2)
        throw InputError("case.yaml", "gas.cells", "block " + std::to_string(comm.rank()));
    });
    ADD_FAILURE() << "no process threw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block " + std::to_string(comm.size() / 2)),
              std::string::npos)
        << e.what();
  }
}

TEST(Together, NothingThrownNothingShared) {
  const Communicator comm = Communicator::world();
  int ran = 0;
  EXPECT_NO_THROW(comm.together([&] { ++ran; }));
  EXPECT_EQ(ran, 1);
}

}  // namespace
}  // namespace rodbed
