// The coupler's side of message rejection: a DEM (bad_dem.cpp) that answers step 3 with garbage, another protocol
// version, a NaN, too few states, another step's reply or a wrong time. Each ends the run (exit status 1) with an
// error naming the dem solver, the message and the problem, and the bad reply is never applied: the output keeps
// exactly the initial state and the states after steps 0, 1, 2, all finite.
#include "coupler_harness.hpp"

#include "cosim/output/run_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace cosim::coupler::testing {
namespace {

struct BadReply {
  const char* mode;
  std::vector<std::string> expected;  // in the coupler's error
};

TEST(CouplerRejection, EveryKindOfBadReplyEndsTheRunNamingTheSolverAndIsNeverApplied) {
  const std::vector<BadReply> cases = {
      {"garbage", {"'dem'", "not a cosim.wire.v1.Envelope"}},
      {"version", {"'dem'", "protocol version 99"}},
      {"nan", {"'dem'", "StepReply", "states.vy[0] is not finite"}},
      {"count", {"the dem solver sent 0 particle states in step 3, its Setup had 1"}},
      {"step", {"the dem solver answered step 4 in step 3"}},
      {"time", {"the dem solver is at t = ", "after step 3"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.mode);
    TempFolder dir(std::string("bad-") + c.mode);
    const auto scenario = dir.write("s.yaml", one_square_scenario(0.01, 0.5, 0.5, 1e-3, 0.01, 1e-3) +
                                                  "coupling: {timeout: 20, dem_executable: " +
                                                  binary("bad_dem").string() + "}\n");
    const auto out = dir.path() / "run.h5";
    ::setenv("COSIM_BAD_DEM", c.mode, 1);  // inherited by the coupler, then by the DEM it starts
    const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
    ::unsetenv("COSIM_BAD_DEM");
    EXPECT_EQ(r.status.describe(), "exit status 1") << r.err;
    EXPECT_LT(r.seconds, 10.0) << "a bad reply must end the run at once, not after the 20 s timeout";
    EXPECT_NE(r.err.find("the dem solver"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("step 3"), std::string::npos) << r.err;
    for (const auto& text : c.expected) EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    // Initial state + after steps 0, 1, 2; the reply to step 3 was not applied.
    output::RunFileReader file(out);
    ASSERT_EQ(file.frame_count(), 4u) << r.err;
    EXPECT_NEAR(file.frame(3).time, 3e-3, 1e-12);
    for (std::size_t f = 0; f < file.frame_count(); ++f) {
      const auto frame = file.frame(f);
      for (const auto& v : frame.velocity) EXPECT_TRUE(std::isfinite(v.x()) && std::isfinite(v.y())) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace cosim::coupler::testing
