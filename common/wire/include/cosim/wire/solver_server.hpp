// The solver side of the protocol, shared by every solver executable (`dem serve`, `fluid serve`, the drag-law
// fluid, the fakes in tests): bind the endpoint, answer Hello with a Handshake (and, for a DEM, the Setup),
// then answer each request until Shutdown. A solver only implements SolverBackend.
//
// Sequence seen by the solver (docs/coupling.md):
//   <- Hello            -> Handshake [-> Setup (a DEM: shapes and initial state)]
//   <- Setup (a fluid)  -> Ready
//   <- StepRequest      -> StepReply          (repeated)
//   <- FrameRequest     -> FluidFrame         (when the coupler writes an output frame; fluids only)
//   <- Shutdown         -> Shutdown           (then serve() returns 0)
// An exception thrown by the backend is sent to the coupler as an ErrorReport (with the step, if any) and
// serve() returns 1; so the coupler can name what went wrong.
#pragma once

#include "cosim/wire/messages.hpp"

#include <chrono>
#include <optional>
#include <string>

namespace cosim::wire {

/// What a solver executable implements. Every method may throw std::exception to report a failure.
class SolverBackend {
 public:
  virtual ~SolverBackend() = default;

  struct Started {
    Handshake handshake;
    std::optional<Setup> setup;  ///< a DEM sends its shapes and initial state right after the Handshake
  };
  /// Reads the scenario of `hello` and builds the solver.
  virtual Started start(const Hello& hello) = 0;
  /// A fluid receives the particle cores and the initial state; returns when its mesh is built.
  virtual Ready accept_setup(const Setup& setup);
  /// Advances one step as described on StepRequest in cosim.proto.
  virtual StepReply step(const StepRequest& request) = 0;
  /// The current mesh and fields (solvers with provides_fluid_fields only).
  virtual FluidFrame frame(const FrameRequest& request);
};

struct ServeOptions {
  /// Longest wait for the coupler's next message. The coupler may wait for the other solver in between, so
  /// this is generous; a coupler that vanished without a Shutdown ends the solver after this time.
  std::chrono::milliseconds idle_timeout{std::chrono::minutes(10)};
  /// Process id of the coupler that spawned this solver (0: none). The solver exits when it is gone.
  long parent_pid = 0;
};

/// Serves `backend` on `endpoint` until Shutdown (returns 0) or a failure (returns 1, after reporting it to
/// the coupler when the channel still works, and logging it on stderr).
int serve(const std::string& endpoint, SolverBackend& backend, const ServeOptions& options = {});

}  // namespace cosim::wire
