// SIGINT and SIGTERM as a question a time loop asks before writing a checkpoint and stopping: while a
// StopSignals lives, both are blocked in the calling thread (and in threads it starts afterwards: create it
// first), and pending() takes a pending one. No handler, no global state. The same mechanism as the coupler's
// cosim::coupler::StopSignals, for the solvers' own time loops (`dem run`).
#pragma once

#include <signal.h>

#include <optional>

namespace cosim::output {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();  ///< restores the previous signal mask (a signal still pending is then delivered)
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The number of a pending SIGINT or SIGTERM (consumed), or nothing. Never blocks.
  std::optional<int> pending();

 private:
  sigset_t stop_set_;
  sigset_t previous_;
};

/// The conventional exit status of a process stopped by `signal`: 128 + signal (130 for SIGINT, 143 for SIGTERM).
inline int exit_code_for_signal(int signal) { return 128 + signal; }

}  // namespace cosim::output
