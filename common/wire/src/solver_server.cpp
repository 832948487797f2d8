// The solver-side request loop (see solver_server.hpp).
#include "cosim/wire/solver_server.hpp"

#include "cosim/wire/channel.hpp"

#include <csignal>
#include <cstdio>
#include <signal.h>

namespace cosim::wire {

Ready SolverBackend::accept_setup(const Setup&) {
  throw std::runtime_error("this solver takes no Setup from the coupler");
}

FluidFrame SolverBackend::frame(const FrameRequest&) {
  throw std::runtime_error("this solver provides no fluid fields");
}

namespace {

/// Thrown from the wait hook when the coupler that spawned us is gone.
struct ParentGone : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::optional<std::uint64_t> step_of(const Message& m) {
  if (const auto* r = std::get_if<StepRequest>(&m)) return r->step;
  if (const auto* r = std::get_if<FrameRequest>(&m)) return r->step;
  return std::nullopt;
}

}  // namespace

int serve(const std::string& endpoint, SolverBackend& backend, const ServeOptions& options) {
  ChannelOptions channel_options;
  channel_options.receive_timeout = options.idle_timeout;
  channel_options.poll_interval = std::chrono::milliseconds(200);
  if (options.parent_pid > 0) {
    const pid_t parent = static_cast<pid_t>(options.parent_pid);
    channel_options.while_waiting = [parent] {
      if (::kill(parent, 0) != 0) throw ParentGone("the coupler (pid " + std::to_string(parent) + ") is gone");
    };
  }
  std::optional<Channel> channel;
  try {
    channel.emplace(Channel::bind(endpoint, "coupler", channel_options));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "serve: %s\n", e.what());
    return 1;
  }

  std::optional<std::uint64_t> current_step;
  std::uint64_t next_step = 0;  // StepRequests come in order 0, 1, 2, ...
  try {
    const auto hello = channel->receive_as<Hello>();
    auto started = backend.start(hello);
    channel->send(started.handshake);
    if (started.setup) channel->send(*started.setup);
    for (;;) {
      Message request = channel->receive();
      current_step = step_of(request);
      if (auto* step = std::get_if<StepRequest>(&request)) {
        if (step->step != next_step)
          throw WireError("StepRequest for step " + std::to_string(step->step) + ", expected step " +
                          std::to_string(next_step));
        channel->send(backend.step(*step));
        ++next_step;
      } else if (auto* setup = std::get_if<Setup>(&request)) {
        channel->send(backend.accept_setup(*setup));
      } else if (auto* frame = std::get_if<FrameRequest>(&request)) {
        channel->send(backend.frame(*frame));
      } else if (std::holds_alternative<Shutdown>(request)) {
        channel->send(Shutdown{"acknowledged"});
        return 0;
      } else if (auto* error = std::get_if<ErrorReport>(&request)) {
        std::fprintf(stderr, "serve: the coupler stopped: %s\n", error->message.c_str());
        return 1;
      } else {
        throw WireError("unexpected " + std::string(message_name(request)) + " from the coupler");
      }
    }
  } catch (const ParentGone& e) {
    std::fprintf(stderr, "serve: %s; exiting\n", e.what());
    return 1;
  } catch (const PeerTimeout& e) {
    std::fprintf(stderr, "serve: %s; exiting\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "serve: %s\n", e.what());
    try {
      channel->send(ErrorReport{e.what(), current_step.has_value(), current_step.value_or(0)});
    } catch (const std::exception&) {
      // The coupler is unreachable as well: stderr is all that is left.
    }
    return 1;
  }
}

}  // namespace cosim::wire
