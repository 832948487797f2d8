// libFuzzer harness: a file given as `particles.from` (a prepared packing, an earlier run file) -> RunFileReader
// -> everything `dem` reads from it (dem/src/from_scenario.cpp): the particle shapes and the last frame.
// The bytes are written to a scratch file per process (HDF5 opens files by name). As the programs do
// (dem::check_particle_source, output/foreign_file_guard.hpp), the file is read in a child process first, and in
// this process only when the child read it without error. Expected: OutputError naming the file (a clean refusal,
// or ForeignFileCrash when libhdf5 crashed in the child). A finding: a crash, a sanitizer report or a leak in this
// process, any other exception. libhdf5 itself is not instrumented, so coverage guidance stops at its API.
#include "cosim/output/foreign_file_guard.hpp"
#include "cosim/output/run_file.hpp"

#include <hdf5.h>
#include <sanitizer/common_interface_defs.h>
#include <sanitizer/lsan_interface.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

// libhdf5 keeps freed blocks in its own free lists (H5FL) and hands them out again without malloc: a block
// allocated under leak checking and reused inside the unchecked re-read below would be reported as leaked there.
// With the lists limited to nothing every free goes back to malloc, so each allocation is judged where it is made.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5set_free_list_limits(0, 0, 0, 0, 0, 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cosim;
  static const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("cosim_fuzz_run_file_" + std::to_string(::getpid()) + ".h5");
  {
    std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const auto read = [] {
    const output::RunFileReader reader(scratch);
    (void)reader.scenario_yaml();
    (void)reader.particles();
    if (reader.frame_count() > 0) (void)reader.frame(reader.frame_count() - 1);
    (void)reader.series_com();
  };
  // In the child libFuzzer's death callback is dropped first: a libhdf5 abort there is the guard's case, not a
  // finding of this process, and must not leave a crash-* reproducer behind.
  const auto read_in_child = [&] {
    __sanitizer_set_death_callback(nullptr);
    read();
  };
  try {
    output::read_in_child_first(scratch, read_in_child);
    read();  // the child read it: so does the program, here with leak detection
  } catch (const output::ForeignFileCrash&) {
    // libhdf5 crashed in the child (e.g. finding 6): the programs refuse the file by name; nothing runs here.
  } catch (const output::OutputError&) {
    // Refused cleanly in the child. The child's coverage never reaches libFuzzer, so the same read runs here too,
    // to guide the fuzzer through the refusal paths; a program never reads a refused file in its own process, so
    // what libhdf5 leaks on this path (finding 2) is exempt from leak checking.
    __lsan_disable();
    try {
      read();
    } catch (const output::OutputError&) {
    }
    __lsan_enable();
  }
  return 0;
}
