// A solver child process: spawned with posix_spawn from an argument vector (never a shell), in its own process
// group (so a Ctrl-C on the terminal reaches only the coupler, which then stops the solvers in order), with
// SIGINT/SIGTERM reset to their defaults and an empty signal mask.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim::coupler {

/// How a child process ended.
struct ExitStatus {
  bool signaled = false;  ///< killed by a signal (then `signal` is set), else exited (then `code` is set)
  int code = 0;
  int signal = 0;
  bool success() const { return !signaled && code == 0; }
  /// "exit status 3" or "signal 9 (Killed)".
  std::string describe() const;
};

/// Where the child's standard output and error go (default: inherited from the coupler).
struct OutputRedirect {
  std::optional<std::filesystem::path> stdout_file;
  std::optional<std::filesystem::path> stderr_file;
};

class SolverProcess {
 public:
  /// Starts `executable` with `arguments` (argv[1..]). `name` is used in messages ("dem", "fluid").
  /// @throws std::runtime_error naming the executable when it cannot be started.
  static SolverProcess spawn(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                             std::string name, const OutputRedirect& redirect = {});

  SolverProcess(SolverProcess&& other) noexcept;
  SolverProcess& operator=(SolverProcess&& other) noexcept;
  SolverProcess(const SolverProcess&) = delete;
  SolverProcess& operator=(const SolverProcess&) = delete;
  /// Stops the process if it still runs (SIGTERM, then SIGKILL after 2 s) and reaps it.
  ~SolverProcess();

  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }

  /// The exit status if the process has ended (reaps it), without blocking.
  std::optional<ExitStatus> poll();
  /// Waits up to `timeout` for the process to end.
  std::optional<ExitStatus> wait_for(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL after `grace`; returns how it ended.
  ExitStatus terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

 private:
  SolverProcess(pid_t pid, std::string name) : pid_(pid), name_(std::move(name)) {}
  pid_t pid_ = -1;
  std::string name_;
  std::optional<ExitStatus> status_;
};

/// The executable `name` in the folder of the running program (/proc/self/exe).
std::filesystem::path sibling_executable(const std::string& name);

}  // namespace cosim::coupler
