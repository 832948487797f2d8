// read_in_child_first (foreign_file_guard.hpp): fork, read in the child, report through a pipe and the exit status.
#include "cosim/output/foreign_file_guard.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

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

std::string read_all(int fd) {
  std::string bytes;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return bytes;
    bytes.append(buffer, static_cast<std::size_t>(n));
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

void read_in_child_first(const std::filesystem::path& path, const std::function<void()>& read) {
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
  const std::string answer = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  pid_t waited = 0;
  do waited = ::waitpid(pid, &status, 0);
  while (waited < 0 && errno == EINTR);
  if (waited != pid) throw OutputError(path.string() + ": cannot check it in a child process: waitpid: " + std::strerror(errno));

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
