// The files of one run, checked against each other before anything is written (run_paths.hpp).
#include "cosim/output/run_paths.hpp"

#include <sys/stat.h>

#include <array>
#include <cstring>
#include <fstream>
#include <system_error>

#include "cosim/output/checkpoint_file.hpp"
#include "cosim/output/foreign_file_guard.hpp"
#include "cosim/output/xdmf.hpp"

namespace cosim::output {
namespace {

namespace fs = std::filesystem;

// A dangling symbolic link is followed by open(O_CREAT): the file would be created at its target.
fs::path follow_dangling_links(fs::path path) {
  std::error_code error;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(path, error)); ++hops) {
    const fs::path target = fs::read_symlink(path, error);
    if (error) break;
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  return path;
}

struct Entry {
  std::string role;
  fs::path path;
  FileIdentity identity;
};

std::string describe(const Entry& entry) {
  return entry.role.empty() ? entry.path.string() : entry.role + " " + entry.path.string();
}

// The HDF5 signature, at byte 0 or after a user block (512, 1024, 2048, ... bytes; HDF5 spec, "Superblock").
bool has_hdf5_signature(const fs::path& path) {
  static constexpr std::array<char, 8> kSignature = {'\211', 'H', 'D', 'F', '\r', '\n', '\032', '\n'};
  std::ifstream in(path, std::ios::binary);
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (!in || error) return false;
  for (std::uintmax_t offset = 0; offset + kSignature.size() <= size; offset = offset == 0 ? 512 : 2 * offset) {
    std::array<char, 8> bytes{};
    in.seekg(static_cast<std::streamoff>(offset));
    if (!in.read(bytes.data(), bytes.size())) return false;
    if (bytes == kSignature) return true;
  }
  return false;
}

bool looks_like_xdmf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find("<Xdmf") != std::string::npos;
}

// What an existing file that must not be replaced is, for the message.
std::string what_it_is(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) return "a folder";
  if (!fs::is_regular_file(status)) return "not a regular file";
  const std::string size = std::to_string(fs::file_size(path, error)) + " bytes";
  return has_hdf5_signature(path) ? "an HDF5 file of " + size : "a file of " + size;
}

bool is_checkpoint(const fs::path& path) {
  if (!has_hdf5_signature(path)) return false;
  try {
    read_in_child_first(path, [&] {
      const H5File file = H5File::open_read(path);
      if (!file.has_attribute("/", "format") || file.string_attribute("/", "format") != kCheckpointFormat)
        throw OutputError(path.string() + ": no root attribute format = \"" + std::string(kCheckpointFormat) + "\"");
    });
    return true;
  } catch (const OutputError&) {
    return false;
  }
}

void check_distinct(const std::vector<Entry>& entries) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (std::size_t j = i + 1; j < entries.size(); ++j) {
      if (!(entries[i].identity == entries[j].identity)) continue;
      const FileIdentity& a = entries[i].identity;
      std::string shared;
      if (a.exists && a.resolved != entries[j].identity.resolved)
        shared = " (hard links to one inode)";
      else if (entries[i].path != entries[j].path)
        shared = " (" + a.resolved.string() + ")";
      throw OutputError(describe(entries[i]) + " and " + describe(entries[j]) + " are the same file" + shared +
                        ": a run never writes over one of its own inputs or outputs; give them different names");
    }
  }
}

void check_replaceable(const RunPaths& paths, const Entry& output, const std::optional<Entry>& sidecar,
                       const std::optional<Entry>& checkpoint, const std::optional<Entry>& temporary,
                       OverwritePolicy overwrite) {
  const bool force = overwrite == OverwritePolicy::kOverwrite;
  if (output.identity.exists) {
    if (!force)
      throw OutputError(output.path.string() + ": exists; refusing to overwrite it (use --force to replace it)");
    if (!fs::is_regular_file(output.path) || !has_hdf5_signature(output.path))
      throw OutputError(describe(output) + ": exists and is not an HDF5 file (" + what_it_is(output.path) +
                        "); --force replaces only an earlier run file");
  }
  if (sidecar) check_sidecar_replaceable(paths.output.path, overwrite);
  if (checkpoint && checkpoint->identity.exists && !is_checkpoint(checkpoint->path))
    throw OutputError(describe(*checkpoint) + ": exists and is not a cosim-granular checkpoint (" +
                      what_it_is(checkpoint->path) +
                      "); a checkpoint replaces only an earlier checkpoint: remove it or name another file");
  if (temporary && temporary->identity.exists) {
    std::error_code error;
    const bool empty = fs::is_regular_file(temporary->path) && fs::file_size(temporary->path, error) == 0;
    if (!empty && !has_hdf5_signature(temporary->path))
      throw OutputError(describe(*temporary) + ": exists and is not an HDF5 file (" + what_it_is(temporary->path) +
                        "); it would be replaced by the next checkpoint: remove it or name another checkpoint");
  }
}

// Rule 2 for one file of the sidecar: `role` names it ("the XDMF sidecar"), `kind` what an earlier one is ("an XDMF
// file"), `is_kind` tells it.
void check_sidecar_file_replaceable(const fs::path& file, const fs::path& run_file, OverwritePolicy overwrite,
                                    const std::string& role, const std::string& kind, bool (*is_kind)(const fs::path&)) {
  if (!file_identity(file).exists) return;
  if (overwrite != OverwritePolicy::kOverwrite)
    throw OutputError(file.string() + ": exists (" + role + " of " + run_file.string() +
                      "); refusing to overwrite it (use --force to replace it, or set output.xdmf: false)");
  if (!fs::is_regular_file(file) || !is_kind(file))
    throw OutputError(file.string() + ": exists and is not " + kind + " (" + what_it_is(file) + "); --force replaces only " +
                      role + " of an earlier run file");
}

}  // namespace

void check_sidecar_replaceable(const fs::path& run_file, OverwritePolicy overwrite) {
  check_sidecar_file_replaceable(xdmf_path_for(run_file), run_file, overwrite, "the XDMF sidecar", "an XDMF file",
                                 looks_like_xdmf);
  check_sidecar_file_replaceable(xdmf_views_path_for(run_file), run_file, overwrite, "the XDMF sidecar's views",
                                 "an HDF5 file", has_hdf5_signature);
}

bool FileIdentity::operator==(const FileIdentity& other) const {
  if (exists != other.exists) return false;
  return exists ? device == other.device && inode == other.inode : resolved == other.resolved;
}

FileIdentity file_identity(const fs::path& path) {
  FileIdentity identity;
  struct stat status {};
  std::error_code error;
  if (::stat(path.c_str(), &status) == 0) {
    identity.exists = true;
    identity.device = static_cast<unsigned long long>(status.st_dev);
    identity.inode = static_cast<unsigned long long>(status.st_ino);
    identity.resolved = fs::canonical(path, error);
    if (error) identity.resolved = fs::absolute(path, error);
    return identity;
  }
  // Not there (yet): where it would be created. `..` is resolved after the links before it, as the kernel does.
  identity.resolved = fs::weakly_canonical(fs::absolute(follow_dangling_links(path), error), error);
  if (error) identity.resolved = fs::absolute(path, error).lexically_normal();
  return identity;
}

RunPaths program_run_paths(const fs::path& output, bool out_given, bool sidecar, const std::optional<fs::path>& checkpoint,
                           const std::optional<fs::path>& restart,
                           const std::vector<std::pair<std::string, fs::path>>& scenario_files) {
  RunPaths paths{.output = {out_given ? "--out" : "output.file", output}, .sidecar = sidecar, .checkpoint = {}, .inputs = {}};
  if (checkpoint) paths.checkpoint = NamedPath{"--checkpoint", *checkpoint};
  for (const auto& [key, path] : scenario_files) paths.inputs.push_back({key, path});
  if (restart) paths.inputs.push_back({"--restart", *restart});
  return paths;
}

void check_run_paths(const RunPaths& paths, OverwritePolicy overwrite) {
  const auto entry = [](std::string role, const fs::path& path) { return Entry{std::move(role), path, file_identity(path)}; };
  std::vector<Entry> entries;
  const Entry output = entry(paths.output.role, paths.output.path);
  entries.push_back(output);
  std::optional<Entry> sidecar, checkpoint, temporary;
  if (paths.sidecar) {
    sidecar = entry("the XDMF sidecar", xdmf_path_for(paths.output.path));
    entries.push_back(*sidecar);
    entries.push_back(entry("the XDMF sidecar's views", xdmf_views_path_for(paths.output.path)));
  }
  if (paths.checkpoint) {
    checkpoint = entry(paths.checkpoint->role, paths.checkpoint->path);
    temporary = entry("the checkpoint's temporary file", checkpoint_temporary(paths.checkpoint->path));
    entries.push_back(*checkpoint);
    entries.push_back(*temporary);
  }
  for (const NamedPath& input : paths.inputs) entries.push_back(entry(input.role, input.path));
  check_distinct(entries);
  check_replaceable(paths, output, sidecar, checkpoint, temporary, overwrite);
}

}  // namespace cosim::output
