// libFuzzer harness: a file given as `particles.from` (a prepared packing, an earlier run file) -> RunFileReader
// -> everything `dem` reads from it (dem/src/from_scenario.cpp): the particle shapes and the last frame.
// The bytes are written to a scratch file per process (HDF5 opens files by name). Expected: OutputError naming
// the file. A finding: a crash, a sanitizer report, a leak, any other exception; note that libhdf5 itself is
// not instrumented, so coverage guidance stops at its API.
#include "cosim/output/run_file.hpp"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cosim;
  static const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("cosim_fuzz_run_file_" + std::to_string(::getpid()) + ".h5");
  {
    std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const output::RunFileReader reader(scratch);
    (void)reader.scenario_yaml();
    const auto shapes = reader.particles();
    if (reader.frame_count() > 0) (void)reader.frame(reader.frame_count() - 1);
    (void)reader.series_com();
  } catch (const output::OutputError&) {
  }
  return 0;
}
