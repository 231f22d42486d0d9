// The processes of a run and the global reductions among them: every sum, maximum or minimum
// that a quantity of the whole bed needs (kinetic energy, contact counts, fluid-force sums, bed
// profiles, the guards' verdicts) goes through here, and so do the messages between processes
// (ghost rods, migrating rods, gathered checkpoints), so that spreading a run over processes
// changes this class, not its callers. `single()` is one process: rank 0 of 1, each reduction
// returns its argument and no message is sent. `world()` is every process that mpirun started
// (MPI_COMM_WORLD). Floating-point sums are gathered and added in rank order, so a run at a
// given process count is bit-for-bit reproducible; integer sums, min and max do not depend on
// any order.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rodbed/core/byte_buffer.hpp"
#include "rodbed/core/error.hpp"

#include "rodbed/core/types.hpp"

namespace rodbed {

class Communicator {
 public:
  // The only process of a run without MPI.
  static Communicator single() { return Communicator(); }
  // Every process of the run (one, without mpirun or before MPI is initialised).
  static Communicator world();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }  // writes files, prints

  // Sums over all processes (floating-point sums in rank order, so a run at a given process
  // count is reproducible).
  [[nodiscard]] double sum(double local) const;
  [[nodiscard]] std::size_t sum(std::size_t local) const;
  [[nodiscard]] Vec3 sum(const Vec3& local) const;
  template <std::size_t N>
  [[nodiscard]] std::array<double, N> sum(const std::array<double, N>& local) const {
    std::array<double, N> out = local;
    sum_in_place(out);
    return out;
  }
  // Element-wise sums of arrays of any length (profiles, histograms), in place.
  void sum_in_place(std::span<double> values) const;

  [[nodiscard]] double max(double local) const;
  // Element-wise maxima of a few values in one reduction.
  void max_in_place(std::span<double> values) const;
  [[nodiscard]] double min(double local) const;
  [[nodiscard]] bool any(bool local) const;  // true if true on any process (a tripped guard)
  [[nodiscard]] bool all(bool local) const;
  // The message of the lowest rank that has one, on every rank (a guard that trips anywhere
  // stops every process with one message).
  [[nodiscard]] std::optional<std::string> first_message(
      const std::optional<std::string>& local) const;
  [[nodiscard]] long long sum(long long local) const;
  [[nodiscard]] long long max(long long local) const;

  // Messages. exchange: send[k] goes to peers[k] and the result's [k] is what peers[k] sent
  // here (the relation must be symmetric: each peer lists this rank too). all_to_all: send[r]
  // goes to rank r (size() buffers); the result's [r] came from rank r. gather: every rank's
  // buffer on the root, in rank order (empty elsewhere). broadcast: the root's buffer everywhere.
  [[nodiscard]] std::vector<ByteBuffer> exchange(std::span<const int> peers,
                                                 std::span<const ByteBuffer> send) const;
  // The same with the sizes of what arrives known beforehand (recv_bytes[k] from peers[k]): one
  // message each way per peer (the ghost refresh and the reverse sums of every step).
  [[nodiscard]] std::vector<ByteBuffer> exchange(std::span<const int> peers,
                                                 std::span<const ByteBuffer> send,
                                                 std::span<const std::size_t> recv_bytes) const;
  [[nodiscard]] std::vector<ByteBuffer> all_to_all(std::span<const ByteBuffer> send) const;
  [[nodiscard]] std::vector<ByteBuffer> gather(const ByteBuffer& local) const;
  void broadcast(ByteBuffer& buffer) const;
  // Runs FN on the root only; an exception there is rethrown on every rank with its message
  // (as InputError or RunError, by kind), so that bad input read by the root stops all ranks.
  template <class Fn>
  void on_root(Fn&& fn) const {
    std::optional<std::string> failure;
    int kind = 0;
    if (is_root()) run_guarded(fn, failure, kind);
    rethrow_everywhere(failure, kind);
  }
  // Runs FN on every rank; where it throws on any, every rank throws a RunError (InputError if
  // that was the kind) with the lowest failing rank's message. A failure that one process finds
  // alone (a rod gone non-finite in its block) then stops all of them at the same point, ready
  // for the collective steps of a failed run, instead of leaving the others waiting for a
  // message. One reduction (two on a failure).
  template <class Fn>
  void together(Fn&& fn) const {
    if (size_ == 1) {
      fn();
      return;
    }
    std::optional<std::string> failure;
    int kind = 0;
    run_guarded(fn, failure, kind);
    const std::optional<std::string> first = first_message(
        failure ? std::optional<std::string>(std::to_string(kind) + *failure) : std::nullopt);
    if (!first) return;
    if (first->front() == '1') throw InputError(first->substr(1));
    throw RunError(first->substr(1));
  }
  void barrier() const;

 private:
  Communicator() = default;
  template <class Fn>
  static void run_guarded(Fn& fn, std::optional<std::string>& failure, int& kind);
  void rethrow_everywhere(const std::optional<std::string>& failure, int kind) const;
  // All ranks' values of one double, in rank order, on every rank.
  [[nodiscard]] std::vector<double> all_gather(std::span<const double> local) const;
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;  // MPI_COMM_WORLD
};

// Exception kinds carried by on_root: 1 input error (the file's, key's and message's text), 2 a
// run error, 3 anything else.
template <class Fn>
void Communicator::run_guarded(Fn& fn, std::optional<std::string>& failure, int& kind) {
  try {
    fn();
  } catch (const InputError& e) {
    failure = e.what();
    kind = 1;
  } catch (const RunError& e) {
    failure = e.what();
    kind = 2;
  } catch (const std::exception& e) {
    failure = e.what();
    kind = 3;
  }
}

}  // namespace rodbed
