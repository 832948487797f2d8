// A run too long to finish is refused before it starts, naming the keys, also when the DEM chooses the time step
// (docs/reliability.md, "Resource limits"): material.young = 1e300 makes the stable step ~5e-153 s, and the default
// packing's 0.8 s would be ~1.6e152 steps (before: accepted, never finished); time.end = 1e308 likewise.
#include <gtest/gtest.h>

#include <fstream>

#include "program_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cosim::reliability_testing::fresh_dir;
using cosim::reliability_testing::kSource;
using cosim::reliability_testing::read_text;
using cosim::reliability_testing::run_program;

fs::path run_folder(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir / "prepared");
  fs::copy_file(kSource / "scenarios/default.yaml", dir / "s.yaml");
  fs::copy_file(kSource / "scenarios/prepared/small.h5", dir / "prepared/small.h5");
  return dir;
}

TEST(RunLength, AStepTheDemChoosesTooSmallToFinishIsRefusedByDemAndCouplerNamingTheKeys) {
  const fs::path dir = run_folder("run_length");
  for (const std::string program : {"dem", "coupler"}) {
    for (const std::string set : {"material.young=1e300", "time.end=1e308"}) {
      const auto r = run_program(program, {"run", "s.yaml", "--out", "x.h5", "--set", set}, dir);
      EXPECT_NE(r.exit_code, 0) << program << " " << set << "\n" << r.err;
      EXPECT_NE(r.err.find("s.yaml: time.end = "), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("at the time step the DEM chose"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("more than time.max_steps = 1e+09 (raise time.max_steps to run it)"), std::string::npos)
          << r.err;
      // Refused before the run file exists: dem before it writes, the coupler before it creates the file (only
      // once every solver has accepted its Setup).
      EXPECT_FALSE(fs::exists(dir / "x.h5")) << program << " " << set << ": created a run file";
      EXPECT_FALSE(fs::exists(dir / "x.xmf")) << program << " " << set << ": created a sidecar";
      fs::remove(dir / "x.h5");
      fs::remove(dir / "x.xmf");
      fs::remove(dir / "x.xmf.h5");
    }
  }
  // output.interval = 1e-300 writes every step: 0.8 s / 5.09e-6 s = 1.57e5 frames > the 1e5 of output.max_frames.
  const auto frames = run_program("dem", {"run", "s.yaml", "--out", "x.h5", "--set", "output.interval=1e-300"}, dir);
  EXPECT_EQ(frames.exit_code, 2) << frames.err;
  EXPECT_NE(frames.err.find("more than output.max_frames = 100000 (raise output.max_frames"), std::string::npos)
      << frames.err;
}

// --force replaces an earlier output only when the run goes ahead: a run its DEM refuses leaves the previous run
// file and sidecar byte for byte (before: the coupler had truncated the run file to an empty one by then).
TEST(RunLength, ARefusedRunLeavesThePreviousOutputItWouldReplaceUntouched) {
  const fs::path dir = run_folder("run_length_force");
  // What check_run_paths takes for an earlier output: the HDF5 signature, and an XDMF document.
  const std::string previous_h5 = std::string("\x89HDF\r\n\x1a\n", 8) + "an earlier run", previous_xmf = "<Xdmf>earlier</Xdmf>";
  for (const std::string program : {"dem", "coupler"}) {
    std::ofstream(dir / "x.h5", std::ios::binary) << previous_h5;
    std::ofstream(dir / "x.xmf", std::ios::binary) << previous_xmf;
    const auto r = run_program(program, {"run", "s.yaml", "--out", "x.h5", "--force", "--set", "time.end=1e308"}, dir);
    EXPECT_NE(r.exit_code, 0) << program << "\n" << r.err;
    EXPECT_NE(r.err.find("more than time.max_steps = 1e+09"), std::string::npos) << program << "\n" << r.err;
    EXPECT_EQ(read_text(dir / "x.h5"), previous_h5) << program << " replaced the run file of a run it refused";
    EXPECT_EQ(read_text(dir / "x.xmf"), previous_xmf) << program << " replaced the sidecar of a run it refused";
  }
}

}  // namespace
