// Bad messages sent to the real solvers (`dem serve`, `fluid serve`) by a test playing the coupler: garbage, a wrong
// protocol version, inconsistent and wrong counts, non-finite numbers, out-of-order and unexpected messages, and
// an oversize message. Each is answered with an ErrorReport that names the message and the problem (or, oversize,
// dropped), and none is applied: the next valid request gets exactly (to the bit) the answer of a run that never
// saw the bad ones. An ErrorReport from the coupler ends the run: the solver exits with status 1.
#include "raw_coupler.hpp"

#include "cosim.pb.h"
#include "cosim/wire/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <unistd.h>

namespace cosim::security::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Folder {
 public:
  explicit Folder(const std::string& tag)
      : path_(fs::temp_directory_path() / ("cosim-sec-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Two squares of side 1 cm falling in a 1 m box, dt = 1e-4 s (the DEM's scenario).
const std::string kDemScenario =
    "time: {end: 0.1, dt: 1.0e-4}\n"
    "box: {width: 1.0, height: 1.0}\n"
    "material: {density: 2000, young: 1.0e6}\n"
    "particles:\n  list:\n"
    "    - {vertices: [[0, 0], [0.01, 0], [0.01, 0.01], [0, 0.01]], position: [0.3, 0.5]}\n"
    "    - {vertices: [[0, 0], [0.01, 0], [0.01, 0.01], [0, 0.01]], position: [0.6, 0.5]}\n";

wire::StepRequest dem_step(std::uint64_t step) {
  wire::StepRequest r;
  r.step = step;
  r.time = 1e-4 * static_cast<double>(step);
  r.dt = 1e-4;
  r.loads = {{Eigen::Vector2d(1e-3, 2e-3), 1e-6}, {Eigen::Vector2d(-1e-3, 0.5e-3), -2e-6}};
  return r;
}

/// Sends `bytes`, requires an ErrorReport saying it was rejected and containing every one of `expected`.
void expect_rejected(RawCoupler& solver, const std::string& bytes, const std::vector<std::string>& expected,
                     const std::string& label) {
  SCOPED_TRACE(label);
  solver.send_bytes(bytes);
  const auto answer = solver.receive(20s);
  ASSERT_TRUE(answer) << "no answer to a bad message";
  const auto* error = std::get_if<wire::ErrorReport>(&*answer);
  ASSERT_TRUE(error) << "answered with " << wire::message_name(*answer) << " instead of an ErrorReport";
  EXPECT_NE(error->message.find("rejected, not applied"), std::string::npos) << error->message;
  for (const auto& text : expected) EXPECT_NE(error->message.find(text), std::string::npos) << error->message;
}

std::string with_version(const wire::Message& m, std::uint32_t version) {
  wire::v1::Envelope env;
  env.ParseFromString(wire::encode(m));
  env.set_protocol_version(version);
  return env.SerializeAsString();
}

/// The reply without its wall-clock seconds, which differ run to run.
wire::StepReply physics_of(wire::StepReply r) {
  r.seconds = {};
  return r;
}

/// Hello -> Handshake + Setup, then `steps` valid steps with `between(step)` called before each; returns replies.
std::vector<wire::StepReply> run_dem(RawCoupler& dem, int steps, const std::function<void(int)>& between) {
  dem.send(wire::Hello{"dem", kDemScenario, "two-squares.yaml"});
  EXPECT_EQ(dem.receive_as<wire::Handshake>().kind, wire::SolverKind::dem);
  EXPECT_EQ(dem.receive_as<wire::Setup>().particles.size(), 2u);
  std::vector<wire::StepReply> replies;
  for (int n = 0; n < steps; ++n) {
    between(n);
    dem.send(dem_step(static_cast<std::uint64_t>(n)));
    replies.push_back(physics_of(dem.receive_as<wire::StepReply>()));
  }
  return replies;
}

TEST(SolverRejection, DemServeRejectsEveryBadMessageUnappliedAndGivesTheSameNextAnswer) {
  Folder dir("dem-reject");
  std::vector<wire::StepReply> reference;
  {
    RawCoupler dem("dem", dir.path() / "", {});
    reference = run_dem(dem, 3, [](int) {});
    dem.send(wire::Shutdown{"done"});
    dem.receive_as<wire::Shutdown>();
    EXPECT_EQ(dem.wait().describe(), "exit status 0");
  }
  fs::create_directories(dir.path() / "bad");
  RawCoupler dem("dem", dir.path() / "bad", {});
  const auto replies = run_dem(dem, 3, [&](int n) {
    if (n != 1) return;  // all the bad messages between the first and the second step
    expect_rejected(dem, "\xff\xff\xff\xff not protobuf", {"'coupler'", "not a cosim.wire.v1.Envelope"}, "garbage");
    expect_rejected(dem, with_version(dem_step(1), 2), {"protocol version 2"}, "version");
    auto nan_load = dem_step(1);
    nan_load.loads[1].force.y() = kNaN;
    expect_rejected(dem, wire::encode(nan_load), {"StepRequest", "loads.fy[1] is not finite"}, "NaN load");
    auto inf_time = dem_step(1);
    inf_time.time = std::numeric_limits<double>::infinity();
    expect_rejected(dem, wire::encode(inf_time), {"StepRequest", "time is not finite"}, "infinite time");
    wire::v1::Envelope env;
    env.ParseFromString(wire::encode(dem_step(1)));
    env.mutable_step_request()->mutable_loads()->mutable_torque()->RemoveLast();
    expect_rejected(dem, env.SerializeAsString(), {"StepRequest", "loads.torque has 1 entries, expected 2"},
                    "inconsistent arrays");
    auto one_load = dem_step(1);
    one_load.loads.pop_back();
    expect_rejected(dem, wire::encode(one_load), {"StepRequest", "loads for 1 of 2 particles"}, "wrong count");
    expect_rejected(dem, wire::encode(dem_step(5)), {"StepRequest", "for step 5, expected step 1"}, "wrong step");
    auto wrong_dt = dem_step(1);
    wrong_dt.dt = 2e-4;
    expect_rejected(dem, wire::encode(wrong_dt), {"StepRequest", "dt"}, "wrong dt");
    auto endless = dem_step(1);
    endless.substeps = 4000000000u;  // billions of steps: far past the scenario's end time
    expect_rejected(dem, wire::encode(endless), {"StepRequest of 4000000000 steps", "end time"}, "substeps");
    auto hostile = dem_step(1);  // a time far before the DEM's own opened the cap above to billions of steps
    hostile.time = -1e6;
    hostile.substeps = 2000000000u;
    expect_rejected(dem, wire::encode(hostile), {"StepRequest at t = -1e+06 s, the DEM is at t = "}, "hostile time");
    auto late = dem_step(1);
    late.time += 0.01;
    expect_rejected(dem, wire::encode(late), {"StepRequest at t = ", "the DEM is at t = "}, "another time");
    expect_rejected(dem, wire::encode(wire::Handshake{"x", "y", wire::SolverKind::fluid, {}}),
                    {"unexpected Handshake"}, "wrong type");
    expect_rejected(dem, wire::encode(wire::Hello{"dem", kDemScenario, "again.yaml"}), {"unexpected Hello"},
                    "second Hello");
  });
  ASSERT_EQ(replies.size(), reference.size());
  for (std::size_t n = 0; n < replies.size(); ++n)
    EXPECT_TRUE(replies[n] == reference[n]) << "step " << n << " differs from the run without bad messages";
  // The protocol's end of a run: the coupler's ErrorReport. The solver stops with a non-zero status.
  dem.send(wire::ErrorReport{"the fluid failed", true, 3});
  EXPECT_EQ(dem.wait().describe(), "exit status 1");
  const auto err = dem.stderr_text();
  EXPECT_NE(err.find("rejected (not applied)"), std::string::npos) << err;
  EXPECT_NE(err.find("the coupler stopped: the fluid failed"), std::string::npos) << err;
}

TEST(SolverRejection, DemServeDropsAMessageOverItsConfiguredLimitAndServesOn) {
  Folder dir("dem-oversize");
  RawCoupler dem("dem", dir.path(), {"--max-message-bytes", "4096"});
  std::vector<wire::StepReply> reference;
  {
    fs::create_directories(dir.path() / "ref");
    RawCoupler plain("dem", dir.path() / "ref", {"--max-message-bytes", "4096"});
    reference = run_dem(plain, 2, [](int) {});
  }
  const auto replies = run_dem(dem, 2, [&](int n) {
    if (n != 1) return;
    wire::Hello big{"dem", std::string(5000, '#'), "big.yaml"};  // > 4096 bytes
    dem.send(big);
    EXPECT_FALSE(dem.receive(1500ms)) << "an oversize message was answered";
  });
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_TRUE(replies[1] == reference[1]);
  // The limit is the option's: 4096 passes a 4000-byte message (a Hello, rejected as unexpected, but received).
  dem.send(wire::Hello{"dem", std::string(3900, '#'), "fits.yaml"});
  const auto answer = dem.receive(20s);
  ASSERT_TRUE(answer);
  ASSERT_TRUE(std::holds_alternative<wire::ErrorReport>(*answer));
  EXPECT_NE(std::get<wire::ErrorReport>(*answer).message.find("unexpected Hello"), std::string::npos);
}

/// One square core of side 8 mm in a 2 cm box of fluid, mesh 4 mm (a few hundred unknowns).
const std::string kFluidScenario =
    "time: {end: 0.1, dt: 1.0e-3}\n"
    "box: {width: 0.02, height: 0.02}\n"
    "material: {density: 2000, young: 1.0e6}\n"
    "particles:\n  list:\n"
    "    - {vertices: [[-0.004, -0.004], [0.004, -0.004], [0.004, 0.004], [-0.004, 0.004]], position: [0.01, 0.01]}\n"
    "fluid: {density: 1000, viscosity: 1.0, mesh_size: 4.0e-3, core_ratio: 1.0}\n";

wire::Setup fluid_setup() {
  wire::Setup s;
  const double h = 0.004;
  s.particles.push_back({0, {{-h, -h}, {h, -h}, {h, h}, {-h, h}}, 2000 * 4 * h * h, 2000 * 4 * h * h * (8 * h * h) / 12});
  s.outlines_are_cores = true;
  s.box = {0.02, 0.02, false};
  s.dt = 1e-3;
  s.end_time = 0.1;
  s.initial = {{0, Eigen::Vector2d(0.01, 0.01), 0.0, Eigen::Vector2d::Zero(), 0.0}};
  return s;
}

wire::StepRequest fluid_step(std::uint64_t step) {
  wire::StepRequest r;
  r.step = step;
  r.time = 1e-3 * (static_cast<double>(step) - 1.0);
  r.dt = 1e-3;
  // The core moves up at 1 mm/s and turns: a real ALE step.
  const double t = 1e-3 * static_cast<double>(step);
  r.states = {{0, Eigen::Vector2d(0.01, 0.01 + 1e-3 * t), 0.5 * t, Eigen::Vector2d(0, 1e-3), 0.5}};
  return r;
}

std::vector<wire::StepReply> run_fluid(RawCoupler& fluid, int steps, const std::function<void(int)>& between) {
  fluid.send(wire::Hello{"fluid", kFluidScenario, "one-core.yaml"});
  EXPECT_EQ(fluid.receive_as<wire::Handshake>().kind, wire::SolverKind::fluid);
  fluid.send(fluid_setup());
  EXPECT_GT(fluid.receive_as<wire::Ready>(60s).mesh_triangles, 0u);
  std::vector<wire::StepReply> replies;
  for (int n = 0; n < steps; ++n) {
    between(n);
    fluid.send(fluid_step(static_cast<std::uint64_t>(n)));
    replies.push_back(physics_of(fluid.receive_as<wire::StepReply>(60s)));
  }
  return replies;
}

TEST(SolverRejection, FluidServeRejectsEveryBadMessageUnappliedAndGivesTheSameNextAnswer) {
  Folder dir("fluid-reject");
  std::vector<wire::StepReply> reference;
  {
    RawCoupler fluid("fluid", dir.path(), {});
    reference = run_fluid(fluid, 3, [](int) {});
    fluid.send(wire::Shutdown{"done"});
    fluid.receive_as<wire::Shutdown>();
    EXPECT_EQ(fluid.wait().describe(), "exit status 0");
  }
  fs::create_directories(dir.path() / "bad");
  RawCoupler fluid("fluid", dir.path() / "bad", {});
  const auto replies = run_fluid(fluid, 3, [&](int n) {
    if (n != 1) return;
    expect_rejected(fluid, "\x0a\x05junk", {"'coupler'"}, "garbage");
    expect_rejected(fluid, with_version(fluid_step(1), 0), {"protocol version 0"}, "version");
    auto nan_state = fluid_step(1);
    nan_state.states[0].velocity.x() = kNaN;
    expect_rejected(fluid, wire::encode(nan_state), {"StepRequest", "states.vx[0] is not finite"}, "NaN velocity");
    auto no_states = fluid_step(1);
    no_states.states.clear();
    expect_rejected(fluid, wire::encode(no_states), {"StepRequest", "0 particle states for 1 cores"}, "wrong count");
    wire::v1::Envelope env;
    env.ParseFromString(wire::encode(fluid_step(1)));
    env.mutable_step_request()->mutable_states()->mutable_omega()->Clear();
    expect_rejected(fluid, env.SerializeAsString(), {"StepRequest", "states.omega has 0 entries, expected 1"},
                    "inconsistent arrays");
    auto bad_dt = fluid_step(1);
    bad_dt.dt = -1e-3;
    expect_rejected(fluid, wire::encode(bad_dt), {"StepRequest", "dt"}, "negative dt");
    auto huge_dt = fluid_step(1);
    huge_dt.dt = 1e300;
    expect_rejected(fluid, wire::encode(huge_dt), {"StepRequest dt = ", "is longer than the run (time.end = 0.1"},
                    "dt longer than the run");
    auto many = fluid_step(1);
    many.substeps = 4000000000u;  // the fluid takes one step per request; the step count must not jump
    expect_rejected(fluid, wire::encode(many), {"StepRequest of 4000000000 substeps"}, "substeps");
    auto through_wall = fluid_step(1);  // the 8 mm core's right edge at x = 22.5 mm, past the wall at 20 mm
    through_wall.states[0].position = Eigen::Vector2d(0.0185, 0.01);
    through_wall.states[0].angle = 0.0;
    expect_rejected(fluid, wire::encode(through_wall),
                    {"StepRequest for step 1 (t = 0.001000 s): the cores leave no pore space to mesh: core 0 reaches "
                     "past the right wall (x = 0.02 m): its vertex 1 is at (0.0225, 0.006) m"},
                    "core through a wall");
    expect_rejected(fluid, wire::encode(fluid_setup()), {"Setup", "a second Setup"}, "second Setup");
    expect_rejected(fluid, wire::encode(fluid_step(2)), {"for step 2, expected step 1"}, "wrong step");
  });
  ASSERT_EQ(replies.size(), reference.size());
  for (std::size_t n = 0; n < replies.size(); ++n)
    EXPECT_TRUE(replies[n] == reference[n]) << "step " << n << " differs from the run without bad messages";
  fluid.send(wire::ErrorReport{"the dem blew up", true, 3});
  EXPECT_EQ(fluid.wait().describe(), "exit status 1");
}

// A Setup whose meshing would take minutes and gigabytes is refused at once with the estimate: a 1e-6 m mesh size
// (at least (0.02^2 - 0.008^2) m^2 / (sqrt(3)/4 (1e-6 m)^2) = 7.76e8 triangles), a core of 2000 vertices. Before, both were meshed.
TEST(SolverRejection, FluidServeRefusesASetupTooCostlyToMeshBeforeMeshingIt) {
  Folder dir("fluid-cost");
  RawCoupler fluid("fluid", dir.path(), {});
  std::string fine = kFluidScenario;
  fine.replace(fine.find("mesh_size: 4.0e-3"), 17, "mesh_size: 1.0e-6");
  fluid.send(wire::Hello{"fluid", fine, "fine.yaml"});
  EXPECT_EQ(fluid.receive_as<wire::Handshake>().kind, wire::SolverKind::fluid);
  const auto start = std::chrono::steady_clock::now();
  expect_rejected(fluid, wire::encode(fluid_setup()),
                  {"Setup: meshing the 0.02 m x 0.02 m pore space at fluid.mesh_size = 1e-06 m takes at least "
                   "7.76e+08 triangles, more than the 2e+06 this fluid meshes"},
                  "mesh size");
  wire::Setup many = fluid_setup();
  many.particles[0].outline.clear();
  for (int i = 0; i < 2000; ++i) {
    const double angle = 2.0 * 3.141592653589793 * i / 2000.0;
    many.particles[0].outline.emplace_back(0.004 * std::cos(angle), 0.004 * std::sin(angle));
  }
  expect_rejected(fluid, wire::encode(many), {"Setup: core 0 has 2000 vertices, more than the 64"}, "vertices");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);  // refused, not meshed
  fluid.send(wire::ErrorReport{"done", true, 0});
  EXPECT_EQ(fluid.wait().describe(), "exit status 1");
}

// Cores that leave no pore space are refused at once, naming the cores and where, instead of being given to the
// mesher: two 4 mm squares that overlap (crossing edges at (8, 9) mm), an 8 mm square 1e-9 m from the left wall (under
// the 2e-8 m = 1e-6 of the 2 cm box the fluid resolves), one 1 mm past the floor. Before: "generate_mesh: edge 1 of
// hole 1 crosses another input edge", minutes of refinement into the 1e-9 m gap, "hole 0 is not strictly inside
// the outer polygon". A good Setup is accepted after them.
TEST(SolverRejection, FluidServeNamesCoresThatOverlapOrTouchAWallInsteadOfMeshingThem) {
  Folder dir("fluid-geometry");
  RawCoupler fluid("fluid", dir.path(), {});
  fluid.send(wire::Hello{"fluid", kFluidScenario, "one-core.yaml"});
  EXPECT_EQ(fluid.receive_as<wire::Handshake>().kind, wire::SolverKind::fluid);
  const auto start = std::chrono::steady_clock::now();
  wire::Setup overlap = fluid_setup();
  const double h = 0.002;
  overlap.particles[0].outline = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  overlap.particles.push_back(overlap.particles[0]);
  overlap.particles[1].id = 1;
  overlap.initial[0].position = Eigen::Vector2d(0.006, 0.01);
  overlap.initial.push_back(overlap.initial[0]);
  overlap.initial[1].id = 1;
  overlap.initial[1].position = Eigen::Vector2d(0.009, 0.011);
  expect_rejected(fluid, wire::encode(overlap),
                  {"Setup: the cores leave no pore space to mesh: cores 0 and 1 overlap: edge 1 of core 0 crosses edge "
                   "0 of core 1 at (0.008, 0.009) m"},
                  "overlapping cores");
  wire::Setup touching = fluid_setup();
  touching.initial[0].position = Eigen::Vector2d(0.004 + 1e-9, 0.01);
  expect_rejected(fluid, wire::encode(touching),
                  {"Setup: the cores leave no pore space to mesh: core 0 touches the left wall (x = 0): its vertex 0 is "
                   "at (1e-09, 0.006) m, 1e-09 m from it (a gap under 2e-08 m, 1e-06 of the box's larger side, is not "
                   "meshed)"},
                  "a core touching a wall");
  wire::Setup below = fluid_setup();
  below.initial[0].position = Eigen::Vector2d(0.01, 0.003);
  expect_rejected(fluid, wire::encode(below),
                  {"Setup: the cores leave no pore space to mesh: core 0 reaches past the floor (y = 0): its vertex 0 is "
                   "at (0.006, -0.001) m"},
                  "a core below the floor");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);  // refused, not meshed
  fluid.send(fluid_setup());
  EXPECT_GT(fluid.receive_as<wire::Ready>(60s).mesh_triangles, 0u);
  fluid.send(wire::ErrorReport{"done", true, 0});
  EXPECT_EQ(fluid.wait().describe(), "exit status 1");
}

}  // namespace
}  // namespace cosim::security::testing
