// --set key.path=value: values, creation of keys and sections, and the "--set <key.path>: ..." errors.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace cosim::scenario {
namespace {

using test::error_of;
using test::kMinimal;

Scenario with(const std::vector<std::string>& overrides, const std::string& yaml = kMinimal) {
  return parse_scenario(yaml, "test.yaml", overrides);
}

TEST(ScenarioOverrides, ValuesAreYamlFlowValues) {
  const Scenario s = with({"gravity=[0,-1]", "material.friction=0.1", "box.lid=true", "time.dt=1e-6"});
  EXPECT_EQ(s.gravity, Eigen::Vector2d(0.0, -1.0));
  EXPECT_EQ(s.material.friction, 0.1);
  EXPECT_TRUE(s.box.lid);
  EXPECT_EQ(s.time.dt, 1e-6);
}

TEST(ScenarioOverrides, LaterOverridesWin) {
  EXPECT_EQ(with({"material.friction=0.1", "material.friction=0.2"}).material.friction, 0.2);
}

TEST(ScenarioOverrides, CreateMissingKeysOfAnExistingSection) {
  const std::string yaml =
      kMinimal + "tapping: {amplitude: 0.1}\nfluid: {density: 1000, viscosity: 1, mesh_size: 1e-3}\n";
  const Scenario s =
      with({"tapping.walls=all", "tapping.amplitude=0.2", "fluid.viscosity=2", "fluid.newton.tolerance=1e-6"}, yaml);
  EXPECT_EQ(s.tapping->walls, TappingWalls::all);
  EXPECT_EQ(s.tapping->amplitude, 0.2);
  EXPECT_EQ(s.fluid->viscosity, 2.0);
  EXPECT_EQ(s.fluid->newton.tolerance, 1e-6);
  EXPECT_EQ(s.fluid->newton.max_iterations, 10);
}

TEST(ScenarioOverrides, CreateAWholeSection) {
  const Scenario s =
      with({"tapping.amplitude=0.3", "coupling.every=4", "fluid={density: 1000, viscosity: 1, mesh_size: 1e-3}"});
  ASSERT_TRUE(s.tapping.has_value());
  EXPECT_EQ(s.tapping->amplitude, 0.3);
  EXPECT_EQ(s.tapping->period, 0.4);
  EXPECT_EQ(s.coupling.every, 4);
  ASSERT_TRUE(s.fluid.has_value());
  EXPECT_EQ(s.fluid->mesh_size, 1e-3);
}

TEST(ScenarioOverrides, IndexIntoLists) {
  const Scenario s = with({"particles.list[0].angle=0.5", "particles.list[0].position=[0.02, 0.03]"});
  const ParticleSpec& particle = std::get<ParticleList>(s.particles)[0];
  EXPECT_EQ(particle.angle, 0.5);
  EXPECT_EQ(particle.position, Eigen::Vector2d(0.02, 0.03));
}

TEST(ScenarioOverrides, ReplaceTheParticleSource) {
  const Scenario s = with({"particles={generate: {count: 3, length_scale: 1e-3, corners: [4, 6]}}"});
  EXPECT_EQ(std::get<Generate>(s.particles).count, 3);
}

TEST(ScenarioOverrides, UnknownPaths) {
  EXPECT_EQ(error_of(kMinimal, {"material.frction=0.1"}),
            "--set material.frction: unknown key 'frction' (did you mean 'friction'?)");
  EXPECT_EQ(error_of(kMinimal, {"fluids.viscosity=1"}), "--set fluids: unknown key 'fluids' (did you mean 'fluid'?)");
}

TEST(ScenarioOverrides, BadValues) {
  EXPECT_EQ(error_of(kMinimal, {"material.friction=abc"}), "--set material.friction: expected a number, got 'abc'");
  EXPECT_EQ(error_of(kMinimal, {"material.friction=-0.3"}), "--set material.friction: must be >= 0, got -0.3");
  EXPECT_EQ(error_of(kMinimal, {"gravity=[0, down]"}), "--set gravity[1]: expected a number, got 'down'");
  EXPECT_EQ(error_of(kMinimal, {"tapping.amplitude=0.1", "tapping.walls=sides"}),
            "--set tapping.walls: expected one of 'bottom', 'all', got 'sides'");
  EXPECT_EQ(error_of(kMinimal, {"material.friction="}),
            "--set material.friction: expected a number, got an empty value");
  EXPECT_EQ(error_of(kMinimal, {"gravity=[0, -1"}),
            "--set gravity: cannot read the value '[0, -1' as YAML: end of sequence flow not found");
  EXPECT_EQ(error_of(kMinimal, {"coupling.fluid_endpoint=tcp://host"}),
            "--set coupling.fluid_endpoint: cannot parse endpoint 'tcp://host': missing ':<port>'; expected "
            "tcp://<host>:<port>");
}

TEST(ScenarioOverrides, ErrorsInTheFileKeepTheirFileLocation) {
  // An override elsewhere does not move the location of an error that is in the file.
  EXPECT_EQ(error_of(kMinimal + "tapping: {amplitude: -1}\n", {"material.friction=0.2"}),
            "test.yaml:7:11: tapping.amplitude: must be >= 0, got -1");
}

TEST(ScenarioOverrides, ASectionCreatedWithoutItsRequiredKeys) {
  EXPECT_EQ(error_of(kMinimal, {"fluid.viscosity=2"}),
            "--set fluid.density: missing required value (section 'fluid' was created by --set fluid.viscosity)");
}

TEST(ScenarioOverrides, PathsThatCannotBeWritten) {
  EXPECT_EQ(error_of(kMinimal + "gravity: [0, -9.81]\n", {"gravity.x=1"}),
            "--set gravity.x: 'gravity' is a sequence, not a section with keys");
  EXPECT_EQ(error_of(kMinimal, {"particles.list[3].angle=1"}),
            "--set particles.list[3].angle: index 3 out of range ('particles.list' has 1 items)");
  EXPECT_EQ(error_of(kMinimal, {"box[0]=1"}), "--set box[0]: 'box' is not a sequence, so it has no item [0]");
}

TEST(ScenarioOverrides, MalformedOverrides) {
  EXPECT_EQ(error_of(kMinimal, {"material.friction"}),
            "--set material.friction: expected key.path=value (e.g. --set material.friction=0.1)");
  EXPECT_EQ(error_of(kMinimal, {"=0.1"}), "--set =0.1: expected key.path=value (e.g. --set material.friction=0.1)");
  const std::string syntax =
      ": expected key.path=value with keys separated by '.' and optional [index], e.g. material.friction=0.1 or "
      "particles.list[0].angle=0.5";
  EXPECT_EQ(error_of(kMinimal, {"material..friction=1"}), "--set material..friction=1" + syntax);
  EXPECT_EQ(error_of(kMinimal, {"particles.list[x]=1"}), "--set particles.list[x]=1" + syntax);
}

}  // namespace
}  // namespace cosim::scenario
