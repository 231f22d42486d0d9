// Progress display: plain periodic lines when not on a terminal, in-place redraws on one,
// nothing when quiet; numbers follow from the simulated and wall times given.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <regex>
#include <string>

#include "rodbed/io/progress.hpp"

namespace rodbed {
namespace {

// Everything written to a temporary FILE* (which is not a terminal).
class Capture {
 public:
  Capture() : file_(std::tmpfile()) {}
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  ~Capture() { std::fclose(file_); }
  [[nodiscard]] std::FILE* file() const { return file_; }
  [[nodiscard]] std::string text() const {
    std::fflush(file_);
    std::rewind(file_);
    std::string out;
    for (int c; (c = std::fgetc(file_)) != EOF;) out += static_cast<char>(c);
    return out;
  }

 private:
  std::FILE* file_;
};

TEST(Progress, DurationFormat) {
  EXPECT_EQ(format_duration(0), "0:00:00");
  EXPECT_EQ(format_duration(59.6), "0:01:00");
  EXPECT_EQ(format_duration(3723), "1:02:03");
}

TEST(Progress, LineFormat) {
  EXPECT_EQ(format_progress("run", 0.5, 2.0, 1000, 95.238, 10.5, 31.5),
            "run: t = 0.5 s / 2 s (25.0%), 1000 steps, 95.2 steps/s, elapsed 0:00:11, ETA 0:00:32");
  EXPECT_NE(format_progress("run", 0, 2.0, 0, 0, 0, -1).find("ETA --"), std::string::npos);
}

TEST(Progress, PlainLinesEveryIntervalWhenNotATerminal) {
  const Capture out;
  Progress p("pack", 2.0, ProgressOptions{.out = out.file(), .line_interval_s = 10.0});
  p.update_at(0.0, 0.0, 0);
  p.update_at(5.0, 0.2, 500);  // not due yet
  EXPECT_EQ(out.text(), "");
  p.update_at(10.5, 0.5, 1000);
  p.update_at(15.0, 0.6, 1400);  // not due: 4.5 s after the last line
  p.update_at(21.0, 1.0, 2100);
  p.finish_at(42.0);
  const std::string text = out.text();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  // At 10.5 s (shown rounded to 0:00:11): 1000 steps -> 95.2 steps/s; 0.5 s simulated in 10.5
  // s, 1.5 s left -> ETA 31.5 s.
  const std::string expected =
      "pack: t = 0.5 s / 2 s (25.0%), 1000 steps, 95.2 steps/s, elapsed 0:00:11, ETA 0:00:32\n"
      "pack: t = 1 s / 2 s (50.0%), 2100 steps, 100 steps/s, elapsed 0:00:21, ETA 0:00:21\n"
      "pack: done, t = 1 s, 2100 steps in 0:00:42 (50 steps/s)\n";
  EXPECT_EQ(text, expected);
}

TEST(Progress, RestartedRunMeasuresRatesFromItsFirstUpdate) {
  const Capture out;
  Progress p("run", 10.0,
             ProgressOptions{.out = out.file(), .style = ProgressOptions::Style::lines});
  p.update_at(0.0, 4.0, 40000);  // continuing from a checkpoint at t = 4 s
  p.update_at(10.0, 5.0, 41000);
  // 1000 steps and 1 s simulated in 10 s: 100 steps/s, 5 s left -> ETA 50 s.
  EXPECT_EQ(
      out.text(),
      "run: t = 5 s / 10 s (50.0%), 41000 steps, 100 steps/s, elapsed 0:00:10, ETA 0:00:50\n");
}

TEST(Progress, TerminalStyleRedrawsInPlace) {
  const Capture out;
  Progress p(
      "run", 1.0,
      ProgressOptions{
          .out = out.file(), .style = ProgressOptions::Style::terminal, .redraw_interval_s = 0.2});
  p.update_at(0.0, 0.0, 0);
  p.update_at(0.3, 0.1, 10);
  p.update_at(0.4, 0.15, 15);  // too soon to redraw
  p.update_at(0.6, 0.2, 20);
  p.finish_at(1.0);
  const std::string text = out.text();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);  // only after the closing line
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, AutomaticStyleRedrawsInPlaceOnATerminal) {
  // A pseudo-terminal stands in for an interactive stderr.
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  std::FILE* terminal = std::fopen(::ptsname(master), "w");
  ASSERT_NE(terminal, nullptr);
  {
    Progress p("run", 1.0, ProgressOptions{.out = terminal});
    p.update_at(0.0, 0.0, 0);
    p.update_at(0.5, 0.5, 50);
  }
  std::fclose(terminal);
  char buffer[512] = {};
  const ssize_t n = ::read(master, buffer, sizeof buffer - 1);
  ::close(master);
  ASSERT_GT(n, 0);
  EXPECT_EQ(buffer[0], '\r') << buffer;
  EXPECT_NE(std::string(buffer).find("run: t = 0.5 s / 1 s (50.0%)"), std::string::npos) << buffer;
}

TEST(Progress, QuietPrintsNothing) {
  const Capture out;
  Progress p("run", 1.0, ProgressOptions{.quiet = true, .out = out.file(), .line_interval_s = 0});
  p.update_at(1.0, 0.5, 10);
  p.finish_at(2.0);
  EXPECT_EQ(out.text(), "");
}

}  // namespace
}  // namespace rodbed
