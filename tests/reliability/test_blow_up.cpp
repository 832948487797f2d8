// A run that explodes stops with a diagnosis naming the solver, the step and what to change, exits non-zero and
// keeps its output readable. Each case is provoked with a time step far beyond the stable one.
#include "cosim/output/run_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kBin = fs::path(COSIM_BINARY_DIR) / "bin";
const fs::path kSource = fs::path(COSIM_SOURCE_DIR);

struct Result {
  int exit_code;
  std::string err;
};

/// Runs `program arguments` in `dir` (arguments are fixed strings of this file), stderr captured.
Result run(const std::string& program, const std::string& arguments, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string command = "cd '" + dir.string() + "' && '" + (kBin / program).string() + "' " + arguments +
                              " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cosim_blow_up_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The default packing with dt = 2 ms, 55x the stable step of its stiffest contact (the DEM suggests
// 3.65e-5 s): a particle sinks into the floor by more than a quarter of its area in the second step.
TEST(BlowUp, CoupledDemBlowUpNamesTheDemSolverTheStepTheParticleAndASmallerDt) {
  const fs::path dir = fresh_dir("coupled_dem");
  const Result r = run("coupler", "run '" + (kSource / "scenarios/default.yaml").string() +
                                      "' --set time.dt=2e-3 --out run.h5", dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("the dem solver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blow-up at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("try time.dt <="), std::string::npos) << r.err;
  const cosim::output::RunFileReader reader(dir / "run.h5");
  EXPECT_GE(reader.frame_count(), 1u);  // the initial frame survives the failure
}

// Under sub-cycling (up to 4 DEM steps per coupler request: the default packing in the drag-law fluid, dt = 3e-4 s,
// 8x the stable step; `load_tolerance: 0`, the fixed ramp, so that the first requests span 4 steps: the
// error-controlled step would start at 1 and the blow-up come before it grows) the diagnosis counts in one unit, DEM steps, with the simulated time: the coupler's "DEM
// step N (t = N dt)", the request for DEM steps N+1 to N+k (t = N dt to (N+k) dt, 1 < k <= 4), and the blow-up "at
// step M (t = M dt)" inside it. Before, the two counts had no unit and disagreed ("step 0 (t = 0 s): ... 'dem'
// failed in step 0: DEM blow-up at step 2").
TEST(BlowUp, UnderSubCyclingTheCouplerAndTheDemNameTheSameStepWithItsTime) {
  const fs::path dir = fresh_dir("sub_cycled");
  const double dt = 3e-4;
  const Result r = run("coupler", "run '" + (kSource / "scenarios/default.yaml").string() +
                                      "' --set time.dt=3e-4 --set time.end=0.1 --set 'fluid={density: 1000, viscosity: "
                                      "1.0e-3, mesh_size: 0.01, core_ratio: 0.72}' --set 'coupling={fluid_solver: "
                                      "drag-law, drag_coefficient: 2.0, every: 4, load_tolerance: 0}' --out run.h5", dir);
  EXPECT_NE(r.exit_code, 0);
  const std::regex diagnosis("DEM step ([0-9]+) \\(t = ([-0-9.e+]+) s\\): .*the request for DEM steps ([0-9]+) to "
                             "([0-9]+) \\(t = ([-0-9.e+]+) to ([-0-9.e+]+) s\\) failed: DEM blow-up at step ([0-9]+) "
                             "\\(t = ([-0-9.e+]+) s\\)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, diagnosis)) << r.err;
  const long n = std::stol(m[1]), first = std::stol(m[3]), last = std::stol(m[4]), failed = std::stol(m[7]);
  EXPECT_EQ(first, n + 1);
  EXPECT_GT(last, first);  // a sub-cycled request
  EXPECT_LE(last, n + 4);
  EXPECT_GE(failed, first);
  EXPECT_LE(failed, last);
  // Each time is its step times dt (to the 6 digits printed).
  EXPECT_NEAR(std::stod(m[2]), n * dt, 1e-6 * dt * (n + 1));
  EXPECT_NEAR(std::stod(m[5]), n * dt, 1e-6 * dt * (n + 1));
  EXPECT_NEAR(std::stod(m[6]), last * dt, 1e-6 * dt * last);
  EXPECT_NEAR(std::stod(m[8]), failed * dt, 1e-6 * dt * failed);
  fs::remove_all(dir);
}

// Fluid at rest among three holes, all walls tapped at 1000 m/s over 10 ms, low viscosity, dt = 2 ms: the
// convective Newton iteration diverges in the first step (residual 1.6e10 after 10 iterations on the 1 mm mesh;
// here a 2 mm mesh and 4 iterations, to keep the test short).
TEST(BlowUp, FluidRunWhoseNewtonIterationDivergesStopsNamingTheStep) {
  const fs::path dir = fresh_dir("fluid_newton");
  const Result r = run("fluid", "run '" + (kSource / "tests/fluid_mesh/data/hydrostatic_holes.yaml").string() +
                                    "' --set fluid.viscosity=1e-6 --set fluid.mesh_size=2e-3"
                                    " --set fluid.newton.max_iterations=4"
                                    " --set time.end=0.004 --set time.dt=2e-3"
                                    " --set 'tapping={walls: all, amplitude: 1000, duration: 1.0e-2, period: 0.1,"
                                    " shape: half-sine, start: 0.0, count: 1}' --out run.h5",
                      dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("step 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  const cosim::output::RunFileReader reader(dir / "run.h5");
  EXPECT_GE(reader.frame_count(), 1u);
}

}  // namespace
