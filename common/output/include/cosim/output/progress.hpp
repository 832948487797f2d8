#pragma once
// Progress of a time loop on stderr. On a terminal: one line redrawn in place,
//   t = 0.123 s / 1.0 s (12.3 %)  21,345 steps/s  ETA 0:42
// otherwise plain lines at most every `plain_interval`. update() may be called every step: it reads the clock
// only every `check_every` calls.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace cosim::output {

struct ProgressOptions {
  using Clock = std::chrono::steady_clock;
  std::optional<bool> terminal;                           // default: isatty(fileno(stream))
  std::chrono::duration<double> plain_interval{10.0};     // between plain lines (not a terminal)
  std::chrono::duration<double> redraw_interval{0.2};     // between redraws on a terminal
  std::uint32_t check_every = 64;                         // update() calls between clock reads
  std::FILE* stream = stderr;                             // not owned
  std::function<Clock::time_point()> clock = Clock::now;  // injectable for tests
};

// "t = 0.123 s / 1.0 s (12.3 %)  21,345 steps/s  ETA 0:42" (pure). eta_seconds < 0 prints "ETA --".
std::string format_progress_line(double sim_time, double total_time, double steps_per_second, double eta_seconds);
// 21345.6 -> "21,346"; 12.5 -> "12.5" (values < 100 keep one decimal) (pure).
std::string format_rate(double steps_per_second);
// 42 -> "0:42", 3725 -> "1:02:05" (pure).
std::string format_duration(double seconds);

class ProgressReporter {
 public:
  explicit ProgressReporter(double total_simulated_time, ProgressOptions options = {});
  ~ProgressReporter();  // finishes the terminal line if one is drawn
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // sim_time in s; steps = steps taken since the start.
  void update(double sim_time, std::int64_t steps);
  // Prints the final state (always) and ends the terminal line.
  void finish(double sim_time, std::int64_t steps);

  std::size_t lines_printed() const { return lines_printed_; }

 private:
  void print(double sim_time, std::int64_t steps, ProgressOptions::Clock::time_point now, bool final);

  double total_time_;
  ProgressOptions options_;
  bool terminal_;
  ProgressOptions::Clock::time_point start_;
  ProgressOptions::Clock::time_point last_print_;
  std::uint32_t calls_since_check_ = 0;
  std::size_t lines_printed_ = 0;
  bool line_open_ = false;
};

}  // namespace cosim::output
