#include "cosim/output/stop_signals.hpp"

#include <ctime>

namespace cosim::output {

StopSignals::StopSignals() {
  sigemptyset(&stop_set_);
  sigaddset(&stop_set_, SIGINT);
  sigaddset(&stop_set_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_set_, &previous_);
}

StopSignals::~StopSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

std::optional<int> StopSignals::pending() {
  const timespec zero{0, 0};
  const int s = sigtimedwait(&stop_set_, nullptr, &zero);
  if (s > 0) return s;
  return std::nullopt;
}

}  // namespace cosim::output
