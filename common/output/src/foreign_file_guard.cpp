// read_in_child_first (foreign_file_guard.hpp): fork, read in the child, report through a pipe and the exit status.
#include "cosim/output/foreign_file_guard.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace cosim::output {
namespace {

// The child's exit status: 0 = read without error; kRefused = an exception, whose kind (first byte) and message
// follow on the pipe. Any other status, or a signal, is a crash.
constexpr int kRefused = 86;
constexpr char kOutputErrorKind = 'O', kInvalidArgumentKind = 'I', kOtherKind = 'R';

void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

using Clock = std::chrono::steady_clock;

// Milliseconds left until `until`, rounded up (poll's unit), 0 once it has passed.
int milliseconds_left(Clock::time_point until) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(until - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1'000'000));
}

// Everything the child writes to `fd` until it closes its end. False when `until` passed first.
bool read_all_until(int fd, Clock::time_point until, std::string& bytes) {
  char buffer[4096];
  for (;;) {
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, milliseconds_left(until));
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return false;  // the deadline passed with the child still holding the pipe open
    if (polled < 0) return true;    // cannot poll: treat as end of answer; waitpid below still bounds the wait
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

// Waits for `pid` until `until`. False when it has not exited by then.
bool wait_until(pid_t pid, Clock::time_point until, int& status) {
  for (;;) {
    const pid_t waited = ::waitpid(pid, &status, WNOHANG);
    if (waited == pid) return true;
    if (waited < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
    if (Clock::now() >= until) return false;
    ::usleep(1000);  // the child closed its pipe and is exiting: a few ms at most
  }
}

[[noreturn]] void run_child(int fd, const std::function<void()>& read) {
  int status = 0;
  try {
    read();
  } catch (const OutputError& e) {
    write_all(fd, kOutputErrorKind + std::string(e.what()));
    status = kRefused;
  } catch (const std::invalid_argument& e) {
    write_all(fd, kInvalidArgumentKind + std::string(e.what()));
    status = kRefused;
  } catch (const std::exception& e) {
    write_all(fd, kOtherKind + std::string(e.what()));
    status = kRefused;
  } catch (...) {
    write_all(fd, kOtherKind + std::string("unknown exception"));
    status = kRefused;
  }
  ::close(fd);
  ::_exit(status);  // not exit(): no atexit handler (H5close would flush this process's open files), no stdio flush
}

}  // namespace

void read_in_child_first(const std::filesystem::path& path, const std::function<void()>& read,
                         std::chrono::milliseconds deadline) {
  int fds[2];
  if (::pipe(fds) != 0) throw OutputError(path.string() + ": cannot check it in a child process: pipe: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw OutputError(path.string() + ": cannot check it in a child process: fork: " + std::strerror(error));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], read);
  }
  ::close(fds[1]);
  const Clock::time_point until = Clock::now() + deadline;
  std::string answer;
  int status = 0;
  bool finished = false;
  try {
    finished = read_all_until(fds[0], until, answer) && wait_until(pid, until, status);
  } catch (const std::system_error& e) {
    ::close(fds[0]);
    throw OutputError(path.string() + ": cannot check it in a child process: " + e.what());
  }
  ::close(fds[0]);
  if (!finished) {
    ::kill(pid, SIGKILL);
    int killed = 0;
    while (::waitpid(pid, &killed, 0) < 0 && errno == EINTR) {
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", static_cast<double>(deadline.count()) / 1000.0);
    throw ForeignFileCrash(path.string() + ": libhdf5 did not finish reading it within " + seconds +
                           " s (the child process that reads it first was killed): the file is damaged, or its file "
                           "system does not answer");
  }

  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kRefused && !answer.empty()) {
    const std::string message = answer.substr(1);
    if (answer[0] == kOutputErrorKind) throw OutputError(message);
    if (answer[0] == kInvalidArgumentKind) throw std::invalid_argument(message);
    throw std::runtime_error(message);
  }
  const std::string how = WIFSIGNALED(status)
                              ? "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"
                              : "exited with status " + std::to_string(WEXITSTATUS(status));
  throw ForeignFileCrash(path.string() + ": libhdf5 aborted or crashed reading it (the child process that reads it first " +
                         how + "): the file is damaged or was not written by cosim-granular");
}

}  // namespace cosim::output
