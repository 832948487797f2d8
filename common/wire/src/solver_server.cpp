// The solver-side request loop (see solver_server.hpp).
#include "cosim/wire/solver_server.hpp"

#include "cosim/wire/channel.hpp"
#include "cosim/wire/socket_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <signal.h>
#include <string>

namespace cosim::wire {

Ready SolverBackend::accept_setup(const Setup&) {
  throw InvalidRequest("this solver takes no Setup from the coupler");
}

FluidFrame SolverBackend::frame(const FrameRequest&) {
  throw InvalidRequest("this solver provides no fluid fields");
}

CheckpointDone SolverBackend::checkpoint(const CheckpointRequest&) {
  throw InvalidRequest("this solver cannot write or restore checkpoints");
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

/// Whether process `pid` is a zombie: it has exited and awaits its parent's wait() (/proc/PID/stat, field 3).
bool is_zombie(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t end_of_name = text.rfind(')');  // the name (field 2) may hold spaces and parentheses
  return end_of_name != std::string::npos && end_of_name + 2 < text.size() && text[end_of_name + 2] == 'Z';
}

/// The check, run while waiting for a message, that the coupler `parent` is still there. kill(pid, 0) alone does
/// not tell: it succeeds on a coupler that has died but is not yet reaped (a zombie). A child's parent dying
/// reparents it at once, so for the coupler that spawned this process getppid() changing is the test; a
/// --parent-pid that is not this process's parent (given by hand) is watched by kill(pid, 0) and its state.
std::function<void()> parent_watch(pid_t parent) {
  const auto gone = [parent] { return ParentGone("the coupler (pid " + std::to_string(parent) + ") is gone"); };
  if (::getppid() == parent) {
    return [parent, gone] {
      if (::getppid() != parent) throw gone();
    };
  }
  return [parent, gone] {
    if (::kill(parent, 0) != 0 || is_zombie(parent)) throw gone();
  };
}

/// The socket file of a bound ipc:// endpoint, removed when the solver stops (libzmq 4.3 leaves it): only while
/// it is still the file this solver's bind made (same device and inode), never one another process bound since.
/// Then its folder too, when it is the private socket folder of the coupler `parent_pid` and now empty
/// (socket_folder.hpp): so a coupler killed by SIGKILL leaves no folder once its solvers have stopped.
class IpcSocketFile {
 public:
  IpcSocketFile(const std::string& endpoint, long parent_pid) : parent_pid_(parent_pid) {
    constexpr std::string_view kScheme = "ipc://";
    if (endpoint.rfind(kScheme, 0) != 0 || endpoint.size() == kScheme.size() || endpoint[kScheme.size()] == '@')
      return;  // not ipc, or Linux's abstract namespace (no file)
    path_ = endpoint.substr(kScheme.size());
    struct stat status {};
    if (::lstat(path_.c_str(), &status) != 0 || !S_ISSOCK(status.st_mode)) path_.clear();
    device_ = status.st_dev;
    inode_ = status.st_ino;
  }
  ~IpcSocketFile() {
    struct stat status {};
    if (!path_.empty() && ::lstat(path_.c_str(), &status) == 0 && status.st_dev == device_ && status.st_ino == inode_ &&
        ::unlink(path_.c_str()) == 0)
      remove_private_socket_folder_if_empty(std::filesystem::path(path_).parent_path(), parent_pid_);
  }
  IpcSocketFile(const IpcSocketFile&) = delete;
  IpcSocketFile& operator=(const IpcSocketFile&) = delete;

 private:
  long parent_pid_;
  std::string path_;
  dev_t device_ = 0;
  ino_t inode_ = 0;
};

/// The channel options of a solver: timeouts, size limit, and CURVE from the key files (bad input if wrong).
ChannelOptions channel_options_for(const ServeOptions& options) {
  ChannelOptions channel_options;
  channel_options.receive_timeout = options.idle_timeout;
  channel_options.poll_interval = std::chrono::milliseconds(200);
  channel_options.max_message_bytes = options.max_message_bytes;
  channel_options.curve_setting = "--curve-secret FILE and --curve-allow FILE|DIR";
  if (options.parent_pid > 0) channel_options.while_waiting = parent_watch(static_cast<pid_t>(options.parent_pid));
  if (options.curve_secret.empty() != options.curve_allow.empty())
    throw WireError(options.curve_secret.empty()
                        ? "--curve-allow needs --curve-secret (this solver's own .key_secret file)"
                        : "--curve-secret needs --curve-allow (the coupler's .key file, or a folder of them): a "
                          "CURVE server admits only the clients it knows");
  if (!options.curve_secret.empty()) {
    CurveOptions curve;
    curve.own = read_curve_secret_key(options.curve_secret);
    curve.allowed_clients = read_curve_allow_list(options.curve_allow);
    channel_options.curve = std::move(curve);
  }
  return channel_options;
}

/// Applies one request; returns false after Shutdown. Throws InvalidRequest for a request refused unapplied.
bool answer(Channel& channel, SolverBackend& backend, Message& request, std::uint64_t& next_step,
            std::uint64_t& last_step) {
  if (auto* step = std::get_if<StepRequest>(&request)) {
    // In order: a request takes the steps next_step .. next_step + substeps − 1; a repeat (implicit coupling
    // sub-iteration) redoes the last request's steps, so it carries the last request's step.
    const std::uint64_t expected = step->repeat ? last_step : next_step;
    if (step->step != expected || (step->repeat && next_step == 0))
      throw InvalidRequest("StepRequest " + std::string(step->repeat ? "repeating step " : "for step ") +
                           std::to_string(step->step) + ", expected step " + std::to_string(expected) +
                           (step->repeat && next_step == 0 ? " (no step taken yet)" : ""));
    channel.send(backend.step(*step));
    last_step = step->step;
    next_step = step->step + step->substeps;
  } else if (auto* setup = std::get_if<Setup>(&request)) {
    channel.send(backend.accept_setup(*setup));
  } else if (auto* frame = std::get_if<FrameRequest>(&request)) {
    channel.send(backend.frame(*frame));
  } else if (auto* checkpoint = std::get_if<CheckpointRequest>(&request)) {
    channel.send(backend.checkpoint(*checkpoint));
    if (checkpoint->restore) {  // a restarted solver continues the run's step numbering; nothing to repeat
      next_step = checkpoint->next_step;
      last_step = checkpoint->next_step;
    }
  } else if (std::holds_alternative<Shutdown>(request)) {
    channel.send(Shutdown{"acknowledged"});
    return false;
  } else {
    throw InvalidRequest("unexpected " + std::string(message_name(request)) + " from the coupler");
  }
  return true;
}

/// Reports a refused message to the coupler (if it still listens) and on stderr; the solver keeps serving.
void reject(Channel& channel, const std::string& what, std::optional<std::uint64_t> step) {
  std::fprintf(stderr, "serve: rejected (not applied): %s\n", what.c_str());
  channel.send(ErrorReport{"rejected, not applied: " + what, step.has_value(), step.value_or(0)});
}

}  // namespace

int serve(const std::string& endpoint, SolverBackend& backend, const ServeOptions& options) {
  ChannelOptions channel_options;
  try {
    channel_options = channel_options_for(options);
  } catch (const std::exception& e) {  // key files, named in the message
    std::fprintf(stderr, "serve: %s\n", e.what());
    return kServeBadInput;
  }
  std::optional<IpcSocketFile> socket_file;  // declared before the channel: removed after the socket closes
  std::optional<Channel> channel;
  try {
    channel.emplace(Channel::bind(endpoint, "coupler", std::move(channel_options)));
    socket_file.emplace(channel->endpoint(), options.parent_pid);
    // A port left to the system (tcp://host:*) is only known now: say which, for whoever connects.
    if (channel->endpoint() != endpoint) std::fprintf(stderr, "serve: bound %s\n", channel->endpoint().c_str());
  } catch (const InsecureEndpoint& e) {
    std::fprintf(stderr, "serve: %s\n", e.what());
    return kServeBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "serve: %s\n", e.what());
    return 1;
  }

  std::optional<std::uint64_t> current_step;
  std::uint64_t next_step = 0;  // StepRequests come in order 0, 1, 2, ... (by their substeps)
  std::uint64_t last_step = 0;  // of the last StepRequest: what a repeat must carry
  bool started = false;
  try {
    for (;;) {
      Message request;
      try {
        request = channel->receive();
      } catch (const PeerTimeout&) {
        throw;
      } catch (const WireError& e) {  // did not decode or validate: never applied
        reject(*channel, e.what(), std::nullopt);
        continue;
      }
      current_step = step_of(request);
      if (auto* error = std::get_if<ErrorReport>(&request)) {
        std::fprintf(stderr, "serve: the coupler stopped: %s\n", error->message.c_str());
        return 1;
      }
      try {
        if (!started) {
          const auto* hello = std::get_if<Hello>(&request);
          if (!hello)
            throw InvalidRequest("expected Hello first, got " + std::string(message_name(request)));
          auto start = backend.start(*hello);
          started = true;
          channel->send(start.handshake);
          if (start.setup) channel->send(*start.setup);
        } else if (!answer(*channel, backend, request, next_step, last_step)) {
          return 0;
        }
      } catch (const InvalidRequest& e) {
        reject(*channel, std::string(message_name(request)) + " from 'coupler': " + e.what(), current_step);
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
