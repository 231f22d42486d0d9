#include "rodbed/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace rodbed {

std::string format_duration(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

std::string format_progress(const std::string& label, double t_sim, double t_end, long long steps,
                            double steps_per_s, double elapsed_s, double eta_s) {
  const double percent = t_end > 0 ? 100.0 * std::clamp(t_sim / t_end, 0.0, 1.0) : 100.0;
  return fmt::format(
      "{}: t = {:.6g} s / {:.6g} s ({:.1f}%), {} steps, {:.3g} steps/s, elapsed {}, ETA {}", label,
      t_sim, t_end, percent, steps, steps_per_s, format_duration(elapsed_s),
      eta_s < 0 ? std::string("--") : format_duration(eta_s));
}

Progress::Progress(std::string label, double t_end, bool quiet)
    : Progress(std::move(label), t_end, ProgressOptions{.quiet = quiet}) {}

Progress::Progress(std::string label, double t_end, ProgressOptions options)
    : label_(std::move(label)),
      t_end_(t_end),
      options_(options),
      start_(std::chrono::steady_clock::now()) {
  using Style = ProgressOptions::Style;
  terminal_ = options_.style == Style::terminal ||
              (options_.style == Style::automatic && options_.out != nullptr &&
               ::isatty(::fileno(options_.out)) == 1);
}

double Progress::wall_now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double t_sim, long long steps) {
  update_at(wall_now(), t_sim, steps);
}
void Progress::finish() {
  finish_at(wall_now());
}

std::string Progress::line(double wall_s) const {
  const double rate = wall_s > 0 ? static_cast<double>(steps_ - steps_start_) / wall_s : 0.0;
  // ETA from the simulated-time rate so far: (t_end - t) / (dt_sim / dt_wall).
  const double sim_rate = wall_s > 0 ? (t_sim_ - t_start_) / wall_s : 0.0;
  const double eta = sim_rate > 0 ? std::max(0.0, t_end_ - t_sim_) / sim_rate : -1.0;
  return format_progress(label_, t_sim_, t_end_, steps_, rate, wall_s, eta);
}

void Progress::update_at(double wall_s, double t_sim, long long steps) {
  if (t_start_ < 0) {
    t_start_ = t_sim;
    steps_start_ = steps;
  }
  t_sim_ = t_sim;
  steps_ = steps;
  if (options_.quiet || options_.out == nullptr || finished_) return;
  const double interval = terminal_ ? options_.redraw_interval_s : options_.line_interval_s;
  if (wall_s - last_print_ < interval) return;
  last_print_ = wall_s;
  if (terminal_) {
    // \033[K clears what a longer previous line left on the right.
    std::fprintf(options_.out, "\r%s\033[K", line(wall_s).c_str());
    drawn_ = true;
  } else {
    std::fprintf(options_.out, "%s\n", line(wall_s).c_str());
  }
  std::fflush(options_.out);
}

void Progress::finish_at(double wall_s) {
  if (finished_) return;
  finished_ = true;
  if (options_.quiet || options_.out == nullptr) return;
  const double rate = wall_s > 0 ? static_cast<double>(steps_ - steps_start_) / wall_s : 0.0;
  const std::string done = fmt::format("{}: done, t = {:.6g} s, {} steps in {} ({:.3g} steps/s)",
                                       label_, t_sim_, steps_, format_duration(wall_s), rate);
  if (terminal_) {
    std::fprintf(options_.out, "\r%s\033[K\n", done.c_str());
  } else {
    std::fprintf(options_.out, "%s\n", done.c_str());
  }
  std::fflush(options_.out);
}

}  // namespace rodbed
