// Progress of a long command on stderr: simulated time, percentage, steps/s, elapsed and ETA.
// On a terminal the line is redrawn in place (carriage return) a few times a second; otherwise
// (a log file, CI) a plain line is printed every line_interval_s of wall time. Quiet prints
// nothing.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace rodbed {

struct ProgressOptions {
  enum class Style { automatic, terminal, lines };
  bool quiet = false;
  std::FILE* out = stderr;
  Style style = Style::automatic;  // automatic: terminal when OUT is a tty
  double line_interval_s = 10.0;   // wall time between plain lines
  double redraw_interval_s = 0.2;  // wall time between in-place redraws
};

// One progress line, e.g.
// "run: t = 0.5 s / 2 s (25.0%), 1000 steps, 95.2 steps/s, elapsed 0:00:10, ETA 0:00:32".
// ETA_S < 0 prints "ETA --".
[[nodiscard]] std::string format_progress(const std::string& label, double t_sim, double t_end,
                                          long long steps, double steps_per_s, double elapsed_s,
                                          double eta_s);

// Wall time as H:MM:SS.
[[nodiscard]] std::string format_duration(double seconds);

class Progress {
 public:
  Progress(std::string label, double t_end, bool quiet);
  Progress(std::string label, double t_end, ProgressOptions options);

  // Reports simulated time T_SIM after STEPS steps in total (prints only when due).
  void update(double t_sim, long long steps);
  // Prints the closing line (and ends the in-place line on a terminal). Called once.
  void finish();

  // As update, with the wall time since construction given (for tests and replays).
  void update_at(double wall_s, double t_sim, long long steps);
  void finish_at(double wall_s);

 private:
  [[nodiscard]] double wall_now() const;
  [[nodiscard]] std::string line(double wall_s) const;

  std::string label_;
  double t_end_;
  ProgressOptions options_;
  bool terminal_ = false;
  std::chrono::steady_clock::time_point start_;
  double t_start_ = -1;  // simulated time of the first update (a restart need not begin at 0)
  long long steps_start_ = 0;
  double t_sim_ = 0;
  long long steps_ = 0;
  double last_print_ = 0;
  bool drawn_ = false;  // an in-place line is on screen
  bool finished_ = false;
};

}  // namespace rodbed
