// The private folder of a coupled run's ipc sockets (docs/reliability.md, "Solver lifetime and socket files").
// `coupler run` makes <tmp>/cosim-<coupler pid>-XXXXXX (mkdtemp: mode 0700, so no other user can connect to its
// solvers) and binds each solver it starts at ipc://<folder>/<role>. The folder goes when the run ends, whichever
// process outlives the others: the coupler removes it on every exit path short of SIGKILL, and a solver that
// stops removes its socket file and then, if the folder is its coupler's and empty, the folder (rmdir removes only
// an empty one, so the last solver to stop does it). A folder is left only when all three are killed by SIGKILL.
#pragma once

#include <filesystem>
#include <string>

namespace cosim::wire {

/// The coupler's side: made by the constructor, removed with everything in it by the destructor.
class PrivateSocketFolder {
 public:
  /// @post path() is a new folder, mode 0700, named as is_private_socket_folder expects for this process.
  /// @throws std::runtime_error naming the folder and errno when it cannot be made.
  PrivateSocketFolder();
  ~PrivateSocketFolder();
  PrivateSocketFolder(const PrivateSocketFolder&) = delete;
  PrivateSocketFolder& operator=(const PrivateSocketFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// A private ipc endpoint for a spawned solver: ipc://<folder>/<role>.
  std::string endpoint(const std::string& role) const;

 private:
  std::filesystem::path path_;
};

/// Whether `folder` is the private socket folder of the coupler with process id `coupler_pid`: named
/// cosim-<coupler_pid>-XXXXXX, a real folder (not a link), owned by this process's effective user.
bool is_private_socket_folder(const std::filesystem::path& folder, long coupler_pid);

/// The solver's side, after it removed its socket file from `folder`: removes `folder` when it is the private
/// socket folder of `coupler_pid` and empty. Never throws; anything else is left alone.
void remove_private_socket_folder_if_empty(const std::filesystem::path& folder, long coupler_pid) noexcept;

}  // namespace cosim::wire
