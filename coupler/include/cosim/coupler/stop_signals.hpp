// Ctrl-C and SIGTERM as a question the time loop asks, not a handler: while a StopSignals lives, SIGINT and
// SIGTERM are blocked in the calling thread (and in every thread it starts afterwards, e.g. ZeroMQ's I/O
// threads, so create it first), and pending() takes a pending one. No global state, no async handler.
#pragma once

#include <signal.h>

#include <optional>

namespace cosim::coupler {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();  ///< restores the previous signal mask
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The number of a pending SIGINT or SIGTERM (consumed), or nothing. Never blocks.
  std::optional<int> pending();

 private:
  sigset_t stop_set_;
  sigset_t previous_;
};

}  // namespace cosim::coupler
