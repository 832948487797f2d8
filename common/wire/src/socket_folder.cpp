#include "cosim/wire/socket_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace cosim::wire {
namespace {

std::string name_prefix(long coupler_pid) { return "cosim-" + std::to_string(coupler_pid) + "-"; }
constexpr std::size_t kUniqueSuffix = 6;  // mkdtemp's XXXXXX

}  // namespace

PrivateSocketFolder::PrivateSocketFolder() {
  std::string pattern = (std::filesystem::temp_directory_path() / (name_prefix(::getpid()) + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot make a folder for the solvers' sockets, " + pattern + ": " + std::strerror(errno));
  path_ = pattern;
}

PrivateSocketFolder::~PrivateSocketFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string PrivateSocketFolder::endpoint(const std::string& role) const { return "ipc://" + (path_ / role).string(); }

bool is_private_socket_folder(const std::filesystem::path& folder, long coupler_pid) {
  const std::string name = folder.filename().string(), prefix = name_prefix(coupler_pid);
  if (coupler_pid <= 0 || name.size() != prefix.size() + kUniqueSuffix || name.compare(0, prefix.size(), prefix) != 0)
    return false;
  struct stat status {};
  return ::lstat(folder.c_str(), &status) == 0 && S_ISDIR(status.st_mode) && status.st_uid == ::geteuid();
}

void remove_private_socket_folder_if_empty(const std::filesystem::path& folder, long coupler_pid) noexcept {
  try {
    if (is_private_socket_folder(folder, coupler_pid)) ::rmdir(folder.c_str());  // fails, harmlessly, unless empty
  } catch (...) {  // a path that cannot be converted: nothing to remove
  }
}

}  // namespace cosim::wire
