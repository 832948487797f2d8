// SIGINT and SIGTERM as a question a time loop asks (to write a checkpoint, flush and stop), not a handler:
// while a StopSignals lives, both are blocked in the calling thread (and in every thread it starts afterwards,
// e.g. ZeroMQ's I/O threads: create it first), and pending() takes a pending one. No handler, no global state.
// Used by `dem run` and `coupler run`.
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
