// The processes of a run and the global reductions among them: every sum, maximum or minimum
// that a quantity of the whole bed needs (kinetic energy, contact counts, fluid-force sums, bed
// profiles, the guards' verdicts) goes through here, so that spreading a run over processes
// changes this class, not its callers. The implementation is one process: rank 0 of 1, and each
// reduction returns its argument. Results are the same for any order in which a reduction's
// contributions could arrive only where the reduction says so (integer sums, min, max).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "rodbed/core/types.hpp"

namespace rodbed {

class Communicator {
 public:
  // The only process of a run without MPI.
  static Communicator single() { return Communicator(); }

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
  [[nodiscard]] double min(double local) const;
  [[nodiscard]] bool any(bool local) const;  // true if true on any process (a tripped guard)
  [[nodiscard]] bool all(bool local) const;
  // The message of the lowest rank that has one, on every rank (a guard that trips anywhere
  // stops every process with one message).
  [[nodiscard]] std::optional<std::string> first_message(
      const std::optional<std::string>& local) const;

 private:
  Communicator() = default;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace rodbed
