// Faults: a solver that dies or hangs ends the run within coupling.timeout, naming the solver, its exit status
// and the step; the output keeps every finished frame; SIGINT stops all three processes cleanly, with the final
// frame written; bad input exits 2 without touching any output file.
#include "coupler_harness.hpp"

#include "cosim/output/run_file.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <thread>

namespace cosim::coupler::testing {
namespace {

using namespace std::chrono_literals;

std::string faulty_scenario(const std::string& dem, double timeout, double end = 0.01) {
  // dt = output interval = 1 ms: one frame per step, 0 .. 10.
  return one_square_scenario(0.01, 0.5, 0.5, 1e-3, end, 1e-3) + "coupling: {timeout: " + std::to_string(timeout) +
         ", dem_executable: " + binary(dem).string() + "}\n";
}

TEST(CouplerFaults, DyingSolverEndsTheRunAtOnceNamingItsExitStatusAndTheStep) {
  TempFolder dir("dies");
  // A timeout longer than run_coupler waits (60 s): only noticing the death at once ends the run with exit 1
  // (a coupler that waited for the timeout would be killed by the harness, "signal 9").
  const auto scenario = dir.write("s.yaml", faulty_scenario("fake_dem_dies", 600.0));
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 1") << r.err;
  EXPECT_NE(r.err.find("the dem solver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exit status 3"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("did not answer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step 5 "), std::string::npos) << r.err;
  // States after steps 0 .. 5 were finished (the DEM died in the 6th request, step index 5): 6 frames.
  output::RunFileReader file(out);
  EXPECT_EQ(file.frame_count(), 6u);
  EXPECT_NEAR(file.frame(5).time, 5e-3, 1e-12);
}

TEST(CouplerFaults, HangingSolverEndsTheRunAfterTheTimeoutNamingItAndTheStep) {
  TempFolder dir("hangs");
  const auto scenario = dir.write("s.yaml", faulty_scenario("fake_dem_hangs", 1.0));
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 1") << r.err;
  // Not before the 1 s timeout; the upper bound only catches a hang (run_coupler kills at 60 s).
  EXPECT_GE(r.seconds, 1.0);
  EXPECT_LT(r.seconds, 50.0);
  EXPECT_NE(r.err.find("the dem solver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did not answer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("within 1 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step 5 "), std::string::npos) << r.err;
  output::RunFileReader file(out);
  EXPECT_EQ(file.frame_count(), 6u);
}

/// The DEM step of the coupler's log line "stopped by <signal> at DEM step N"; -1 if absent.
std::int64_t stop_step(const std::string& log) {
  const std::regex at(R"(stopped by \S+ at DEM step (\d+))");
  std::smatch m;
  return std::regex_search(log, m, at) ? std::stoll(m[1]) : -1;
}

// SIGINT to a coupled run without --checkpoint, sent by the DEM itself while it answers step 24 (no clock: the
// signal always lands between the output steps 20 and 30, one frame every 10 steps): the coupler stops at the
// next step boundary, writes that state's frame and series row, stops both solvers and exits 130.
TEST(CouplerFaults, SigintStopsTheCouplerAndItsSolversWithTheFinalFrameWritten) {
  TempFolder dir("sigint");
  // Long enough never to finish by itself; one frame every 10 steps.
  const auto scenario = dir.write(
      "s.yaml", one_square_scenario(0.01, 0.5, 0.5, 1e-5, 1e3, 1e-4) + "coupling: {dem_executable: " +
                    binary("fake_dem_signals").string() + ", fluid_solver: drag-law, drag_coefficient: 1.0}\n" +
                    "fluid: {density: 1000, viscosity: 1.0, mesh_size: 0.01}\n");
  const auto out = dir.path() / "run.h5";
  // 1e7 + 1 frames scheduled (never written: the signal comes first), over output.max_frames' default.
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string(), "--set", "output.max_frames=1e8"}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 130") << r.err;
  EXPECT_NE(r.err.find("stopped by Interrupt"), std::string::npos) << r.err;
  // Both solvers were started and are gone (reaped by the coupler, so no such process any more).
  const std::regex started(R"(started \S+ \(pid (\d+)\))");
  int solvers = 0;
  for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), started); it != std::sregex_iterator(); ++it) {
    ++solvers;
    const pid_t pid = std::stoi((*it)[1]);
    EXPECT_NE(::kill(pid, 0), 0) << "solver pid " << pid << " still exists";
  }
  EXPECT_EQ(solvers, 2) << r.err;
  // The frames of steps 0, 10, 20 and the state the run stopped at (after step 24, off the schedule).
  const std::int64_t stopped_at = stop_step(r.err);
  ASSERT_GT(stopped_at, 24) << r.err;
  output::RunFileReader file(out);
  EXPECT_EQ(file.series_rows(), file.frame_count());
  ASSERT_GE(file.frame_count(), 4u);
  EXPECT_EQ(file.frame(2).step, 20);
  EXPECT_EQ(file.frame(file.frame_count() - 1).step, stopped_at);
  EXPECT_EQ(file.series_int64("step").back(), stopped_at);
}

TEST(CouplerFaults, BadScenarioExitsTwoWithoutCreatingTheOutput) {
  TempFolder dir("bad");
  const auto scenario =
      dir.write("s.yaml", one_square_scenario(0.01, 0.5, 0.5, 1e-3, 0.01, 1e-3) + "coupling: {every: 0}\n");
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 2");
  EXPECT_NE(r.err.find("coupling.every"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CouplerFaults, ExistingOutputIsKeptWithoutForce) {
  TempFolder dir("exists");
  const auto scenario = dir.write("s.yaml", faulty_scenario("fake_dem", 5.0));
  const auto out = dir.write("run.h5", "precious");
  auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 2");
  EXPECT_EQ(read_text(out), "precious");
  // --force replaces only an earlier run file (an HDF5 file), never another file (docs/reliability.md).
  r = run_coupler({"run", scenario.string(), "--out", out.string(), "--force"}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 2");
  EXPECT_NE(r.err.find("exists and is not an HDF5 file"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(out), "precious");
  std::filesystem::remove(out);
  std::filesystem::remove(dir.path() / "run.xmf");
  std::filesystem::remove(dir.path() / "run.xmf.h5");
  r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 0") << r.err;
  r = run_coupler({"run", scenario.string(), "--out", out.string(), "--force"}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 0") << r.err;
  EXPECT_EQ(output::RunFileReader(out).frame_count(), 11u);
}

TEST(CouplerEndpoints, ConnectsToASolverStartedElsewhere) {
  TempFolder dir("external");
  const auto scenario = dir.write("s.yaml", faulty_scenario("fake_dem", 5.0));
  const std::string endpoint = "ipc://" + (dir.path() / "dem.sock").string();
  auto dem = SolverProcess::spawn(binary("fake_dem"), {"serve", endpoint}, "dem",
                                  {dir.path() / "dem.stdout", dir.path() / "dem.stderr"});
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string(), "--dem-endpoint", endpoint}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 0") << r.err;
  EXPECT_NE(r.err.find("connecting to the solver serving at " + endpoint), std::string::npos) << r.err;
  EXPECT_EQ(output::RunFileReader(out).frame_count(), 11u);
  // The coupler's Shutdown ends the external solver normally (the bound only catches a hang).
  const auto status = dem.wait_for(std::chrono::seconds(60));
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->success()) << status->describe();
}

}  // namespace
}  // namespace cosim::coupler::testing
