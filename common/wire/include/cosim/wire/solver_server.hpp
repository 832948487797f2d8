// The solver side of the protocol, shared by every solver executable (`dem serve`, `fluid serve`, the drag-law
// fluid, the fakes in tests): bind the endpoint, answer Hello with a Handshake (and, for a DEM, the Setup),
// then answer each request until Shutdown. A solver only implements SolverBackend.
//
// Sequence seen by the solver (docs/coupling.md):
//   <- Hello            -> Handshake [-> Setup (a DEM: shapes and initial state)]
//   <- Setup (a fluid)  -> Ready
//   <- StepRequest      -> StepReply          (repeated)
//   <- FrameRequest     -> FluidFrame         (when the coupler writes an output frame; fluids only)
//   <- CheckpointRequest -> CheckpointDone    (between steps: write this solver's part of a coupled checkpoint,
//                                              or, after the set-up of a restart, load it; the next StepRequest
//                                              is then the request's next_step)
//   <- Shutdown         -> Shutdown           (then serve() returns 0)
// A request that is rejected — it does not decode or validate (codec.hpp), comes out of order, or the backend
// throws InvalidRequest before applying anything — is answered with an ErrorReport naming the message and the
// problem and is NOT applied: the solver keeps serving, and the next valid request is answered exactly as if the
// bad one had never come (the coupler, on that ErrorReport, ends the run). Any other exception thrown by the
// backend (a blow-up, a failed solve: the state is spoiled) is sent as an ErrorReport (with the step, if any)
// and serve() returns 1; so the coupler can name what went wrong. An ErrorReport from the coupler ends the run
// (returns 1).
#pragma once

#include "cosim/wire/messages.hpp"

#include "cosim/wire/codec.hpp"

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim::wire {

/// Thrown by a backend for a request it refuses before changing any state (wrong counts, wrong dt, a request
/// before its set-up): serve() reports it and keeps serving.
class InvalidRequest : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
  /// Writes this solver's state into its group of the checkpoint file `request.path` (restore = false), or
  /// restores it from there (restore = true). A state that does not fit is refused with InvalidRequest and
  /// changes nothing. The default refuses: a solver without checkpoints.
  virtual CheckpointDone checkpoint(const CheckpointRequest& request);
};

struct ServeOptions {
  /// Longest wait for the coupler's next message. The coupler may wait for the other solver in between, so
  /// this is generous; a coupler that vanished without a Shutdown ends the solver after this time.
  std::chrono::milliseconds idle_timeout{std::chrono::minutes(10)};
  /// Process id of the coupler that spawned this solver (0: none). The solver exits when it is gone.
  long parent_pid = 0;
  /// Largest message accepted from the coupler, bytes (`--max-message-bytes`); larger ones are dropped.
  std::size_t max_message_bytes = kDefaultMaxMessageBytes;
  /// CURVE (`--curve-secret FILE --curve-allow FILE|DIR...`): this solver's .key_secret and the public keys of
  /// the couplers it admits (curve.hpp). Both or neither; neither: plain ZMTP, local endpoints only.
  std::filesystem::path curve_secret;
  std::vector<std::filesystem::path> curve_allow;
};

/// Exit code of serve() for bad input (unreadable key files, a non-local endpoint without keys): nothing served.
inline constexpr int kServeBadInput = 2;

/// Serves `backend` on `endpoint` until Shutdown (returns 0) or a failure (returns 1, after reporting it to
/// the coupler when the channel still works, and logging it on stderr). Returns kServeBadInput, having bound
/// nothing, when the key files are wrong or the endpoint needs CURVE keys that were not given.
int serve(const std::string& endpoint, SolverBackend& backend, const ServeOptions& options = {});

}  // namespace cosim::wire
