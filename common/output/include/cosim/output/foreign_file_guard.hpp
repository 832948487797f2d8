#pragma once
// Reading a user-supplied HDF5 file (particles.from, --restart) in a child process first.
//
// Why: some damaged files make libhdf5 itself misbehave before any of our checks can run — it aborts on a 2^63-byte
// allocation in its metadata cache, or leaks its own objects on an error path (docs/reliability.md, fuzz findings 2
// and 6). Validation before H5Dread cannot reach inside H5Fopen. So the read is first made, exactly as the caller
// will make it, in a forked child that only reads and then `_exit`s: a libhdf5 crash, abort or leak stays in the
// child, and this process turns it into a clear error naming the file. Only when the child read the file without
// error does the caller read it itself.
//
// Invariants: the child writes nothing (no file, no log line: `_exit` skips atexit handlers and stdio buffers, so
// HDF5 files this process holds open are not flushed by the child); the parent's state is untouched; an error the
// child's read throws is rethrown here with its message and kind (OutputError, std::invalid_argument, any other
// std::exception as std::runtime_error), so callers see the errors they saw without the guard.
#include <chrono>
#include <filesystem>
#include <functional>

#include "cosim/output/h5_file.hpp"

namespace cosim::output {

// The child reading `path` did not come back with an answer: killed by a signal (an abort, a segfault, the OOM
// killer) or exited with another status (a sanitizer's report). The message names the file and the status.
class ForeignFileCrash : public OutputError {
 public:
  using OutputError::OutputError;
};

// How long the child may take to read a file before it is killed: far above what reading a packing or a checkpoint
// takes (4–5 ms in process, docs/reliability.md), so that only a file on which libhdf5 loops, or a file system that stops
// answering, ends in this error instead of a hang.
inline constexpr std::chrono::milliseconds kForeignReadDeadline{120'000};

// Runs `read` (which reads `path` as the caller will: same functions, same arguments; its results are dropped) in
// a forked child and waits for it, at most `deadline`. Returns when the child's read succeeded; throws the child's
// error when it failed cleanly, ForeignFileCrash when it crashed or did not finish within `deadline` (the child is
// then killed with SIGKILL and reaped). Cost: one fork and one extra read (docs/reliability.md).
void read_in_child_first(const std::filesystem::path& path, const std::function<void()>& read,
                         std::chrono::milliseconds deadline = kForeignReadDeadline);

}  // namespace cosim::output
