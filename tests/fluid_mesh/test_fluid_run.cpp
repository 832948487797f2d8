// `fluid run` end to end: a hydrostatic box with polygonal holes gives each hole its buoyancy ρ·g·area (1e-6
// relative) and zero torque in the run file; bad holes are rejected with exit code 2 and no output file.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "cosim/geometry/polygon.hpp"
#include "cosim/output/run_file.hpp"
#include "cosim/scenario/loader.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kFluid = fs::path(COSIM_BINARY_DIR) / "bin" / "fluid";
const fs::path kScenario = fs::path(COSIM_SOURCE_DIR) / "tests/fluid_mesh/data/hydrostatic_holes.yaml";

int run_fluid(const std::string& arguments) {
  const std::string command = kFluid.string() + " run " + kScenario.string() + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FluidRun, HydrostaticHolesFeelTheirBuoyancyAndNoTorque) {
  const fs::path out = fs::path(testing::TempDir()) / "fluid_run_hydrostatic.h5";
  fs::remove(out);
  ASSERT_EQ(run_fluid("--out " + out.string() + " --force"), 0);

  const auto s = cosim::scenario::load_scenario(kScenario);
  const double rho = s.fluid->density, g = -s.gravity.y();
  const cosim::output::RunFileReader reader(out);
  ASSERT_EQ(reader.frame_count(), 4u);  // t = 0 and three steps
  const std::size_t last = reader.frame_count() - 1;
  const auto force = reader.frame_row("/fluid/force", last);
  const auto torque = reader.frame_row("/fluid/torque", last);
  ASSERT_EQ(force.size(), 2 * s.holes.size());
  for (std::size_t i = 0; i < s.holes.size(); ++i) {
    const double buoyancy = rho * g * cosim::geometry::area(s.holes[i].vertices);
    const double radius = cosim::geometry::bounding_circle(s.holes[i].vertices).radius;
    std::printf("hole %zu: F = (%.3e, %.10e) N/m, buoyancy %.10e N/m (rel. error %.1e), torque %.2e N·m/m\n", i,
                force[2 * i], force[2 * i + 1], buoyancy, std::abs(force[2 * i + 1] - buoyancy) / buoyancy, torque[i]);
    EXPECT_NEAR(force[2 * i], 0, 1e-6 * buoyancy) << "hole " << i;
    EXPECT_NEAR(force[2 * i + 1], buoyancy, 1e-6 * buoyancy) << "hole " << i;
    EXPECT_NEAR(torque[i], 0, 1e-6 * buoyancy * radius) << "hole " << i;
  }
}

TEST(FluidRun, HoleOutsideTheBoxIsBadInputAndWritesNothing) {
  const fs::path out = fs::path(testing::TempDir()) / "fluid_run_bad_hole.h5";
  fs::remove(out);
  EXPECT_EQ(run_fluid("--out " + out.string() + " --set 'holes[1].position=[0.03, 0.01]'"), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(FluidRun, InvalidTimeStepIsBadInput) {
  const fs::path out = fs::path(testing::TempDir()) / "fluid_run_bad_dt.h5";
  fs::remove(out);
  EXPECT_EQ(run_fluid("--out " + out.string() + " --set 'time.dt=-1'"), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
