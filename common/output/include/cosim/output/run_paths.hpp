#pragma once
// The files of one run, checked against each other before anything is written (docs/reliability.md, "Paths of a
// run"). Two rules:
//  1. No two of them are the same file: not by name, nor through `..`, a symbolic link (to a file or a folder) or a
//     hard link (the same device and inode). A run that wrote its checkpoint over its run file, or its sidecar over
//     its HDF5 file, or truncated the checkpoint it restarts from, lost data and exited 0.
//  2. An existing file is replaced only when it is an earlier output of the same kind: the run file and its sidecar
//     with --force only, and then only an HDF5 file (respectively an XDMF file); the checkpoint (replaced at every
//     checkpoint by design) only a cosim-granular checkpoint; its temporary file only an HDF5 file or an empty one.
// Inputs (the scenario file, particles.from, --restart) are never replaced: rule 1 keeps every output off them.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/output/h5_file.hpp"

namespace cosim::output {

/// One file of a run and the name the user gave it in ("--out", "--checkpoint", "the scenario file",
/// "particles.from", "--restart").
struct NamedPath {
  std::string role;
  std::filesystem::path path;
};

/// Every file one run reads or writes.
struct RunPaths {
  NamedPath output;                     ///< the run file (HDF5)
  bool sidecar = true;                  ///< output.xdmf: its XDMF sidecar xdmf_path_for(output) is written too
  std::optional<NamedPath> checkpoint;  ///< written as <checkpoint>.tmp, then renamed onto <checkpoint>
  std::vector<NamedPath> inputs;        ///< read only
};

/// The files of a `dem run`, `fluid run` or `coupler run`: the run file (`--out` when `out_given`, else the
/// scenario's `output.file`), its sidecar when `sidecar`, `--checkpoint`, `--restart`, and the files the scenario
/// reads, as (key, path) (scenario::files_read).
RunPaths program_run_paths(const std::filesystem::path& output, bool out_given, bool sidecar,
                           const std::optional<std::filesystem::path>& checkpoint,
                           const std::optional<std::filesystem::path>& restart,
                           const std::vector<std::pair<std::string, std::filesystem::path>>& scenario_files);

/// Who a path is on the file system: (device, inode) of the file it reaches when that exists; otherwise the
/// absolute path it would be created at, with `..` and every symbolic link on the way (a dangling one too) resolved.
struct FileIdentity {
  bool exists = false;
  unsigned long long device = 0, inode = 0;  ///< when it exists
  std::filesystem::path resolved;            ///< always: the canonical path (for messages, and identity otherwise)
  bool operator==(const FileIdentity& other) const;
};
FileIdentity file_identity(const std::filesystem::path& path);

/// Applies both rules to every file of `paths` (the sidecar and the checkpoint's temporary file included).
/// @throws OutputError naming both files of a pair and the file they share, or the file that must not be replaced
///         and what it is. Reads nothing but the first bytes of existing outputs (and, for an existing checkpoint,
///         its root attribute `format`, in a child process: foreign_file_guard.hpp).
void check_run_paths(const RunPaths& paths, OverwritePolicy overwrite);

/// Rule 2 for the sidecar xdmf_path_for(run_file) and its views file xdmf_views_path_for(run_file) alone: nothing
/// to check for one that does not exist; otherwise it is replaced only with kOverwrite, and only when it is an XDMF
/// file (respectively an HDF5 file).
/// @throws OutputError naming the sidecar, its run file and what the existing file is.
void check_sidecar_replaceable(const std::filesystem::path& run_file, OverwritePolicy overwrite);

}  // namespace cosim::output
