// Wall-clock laps for the timing breakdown of the coupled step: one steady_clock read per lap
// (about 20 ns), cheap enough to time every phase of every gas step.
#pragma once

#include <chrono>

namespace rodbed {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  // Seconds since construction or the previous lap; starts the next lap.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rodbed
