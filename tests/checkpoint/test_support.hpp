// Helpers of the checkpoint tests (dem run and coupler run): run the executables in a folder, and compare the rows of run files
// byte for byte by step range.
#pragma once

#include "cosim/output/h5_file.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cosim::checkpoint_testing {

/// A fresh folder under the temporary directory (removed first if present).
std::filesystem::path fresh_dir(const std::string& name);
std::string read_text(const std::filesystem::path& path);
/// Runs `<COSIM_BINARY_DIR>/bin/<program> <arguments>` in `dir`; the exit status (stderr in dir/stderr.txt).
int run_program(const std::string& program, const std::string& arguments, const std::filesystem::path& dir);

/// The rows of `dataset` of a run file whose step is in [first, last], as raw bytes: a per-frame dataset of the
/// series, the frames or /fluid (first dimension = frames), or a ragged /fluid dataset with "<name>_offsets".
std::vector<unsigned char> rows(const output::H5File& file, const std::string& dataset, std::int64_t first,
                                std::int64_t last);
/// The row datasets compared: /series/*, /frames/*, and every per-frame or ragged dataset of /fluid (not the
/// mesh, which a new run file writes again).
std::vector<std::string> row_datasets(const output::H5File& file);
/// The last step of /series/step.
std::int64_t last_step(const std::filesystem::path& run_file);

}  // namespace cosim::checkpoint_testing
