// The implicit-coupling keys of the scenario (coupling.scheme, tolerance, max_iterations): defaults, values, and
// the file:line:col errors of bad values (scenarios/README.md documents them). The position reported is
// that of the key, as for every other key (tests/scenario/test_errors.cpp).
#include "cosim/scenario/error.hpp"
#include "cosim/scenario/loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cosim::scenario {
namespace {

const std::string kBase = R"(time: {end: 0.5}
box: {width: 0.06, height: 0.2}
material: {density: 5000, young: 1.0e6}
particles:
  list:
    - {vertices: [[-0.001, -0.001], [0.001, -0.001], [0.001, 0.001], [-0.001, 0.001]], position: [0.03, 0.01]}
)";

std::string error_of(const std::string& coupling) {
  try {
    (void)parse_scenario(kBase + coupling, "test.yaml");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "<no error>";
}

TEST(CouplingKeys, DefaultsAreTheExplicitScheme) {
  const auto s = parse_scenario(kBase, "test.yaml");
  EXPECT_EQ(s.coupling.scheme, CouplingScheme::explicit_staggered);
  EXPECT_EQ(s.coupling.tolerance, 1e-6);
  EXPECT_EQ(s.coupling.max_iterations, 50);
}

TEST(CouplingKeys, ImplicitSchemeWithItsSettingsSurvivesTheResolvedYaml) {
  const auto s = parse_scenario(kBase + "coupling: {scheme: implicit, tolerance: 1.0e-8, max_iterations: 12}\n",
                                "test.yaml");
  EXPECT_EQ(s.coupling.scheme, CouplingScheme::implicit_iterated);
  EXPECT_EQ(s.coupling.tolerance, 1e-8);
  EXPECT_EQ(s.coupling.max_iterations, 12);
  const auto again = parse_scenario(s.resolved_yaml, "test.yaml");
  EXPECT_EQ(again.coupling, s.coupling);
}

TEST(CouplingKeys, BadValuesNameFileLineColumnAndKey) {
  EXPECT_EQ(error_of("coupling: {scheme: iterative}\n"),
            "test.yaml:7:12: coupling.scheme: expected one of 'explicit', 'implicit', got 'iterative'");
  EXPECT_EQ(error_of("coupling: {tolerance: 0}\n"), "test.yaml:7:12: coupling.tolerance: must be in (0, 1), got 0");
  EXPECT_EQ(error_of("coupling: {tolerance: 1.5}\n"),
            "test.yaml:7:12: coupling.tolerance: must be in (0, 1), got 1.5");
  EXPECT_EQ(error_of("coupling: {max_iterations: 0}\n"),
            "test.yaml:7:12: coupling.max_iterations: must be an integer >= 1, got 0");
}

// The fluid-step policy's keys (fluid_step_policy.hpp): defaults, round trip, and their errors.
TEST(CouplingKeys, PulseWindowKeysHaveDefaultsAndSurviveTheResolvedYaml) {
  const auto defaults = parse_scenario(kBase, "test.yaml");
  EXPECT_EQ(defaults.coupling.every_in_pulse, 1);
  EXPECT_EQ(defaults.coupling.pulse_lead, 0.0);
  EXPECT_EQ(defaults.coupling.pulse_tail, 1.0e-3);
  const auto s = parse_scenario(
      kBase + "coupling: {every: 10, every_in_pulse: 2, pulse_lead: 1.0e-4, pulse_tail: 2.5e-3}\n", "test.yaml");
  EXPECT_EQ(s.coupling.every_in_pulse, 2);
  EXPECT_EQ(s.coupling.pulse_lead, 1.0e-4);
  EXPECT_EQ(s.coupling.pulse_tail, 2.5e-3);
  EXPECT_EQ(parse_scenario(s.resolved_yaml, "test.yaml").coupling, s.coupling);
}

TEST(CouplingKeys, BadPulseWindowKeysNameFileLineColumnAndKey) {
  EXPECT_EQ(error_of("coupling: {every_in_pulse: 0}\n"),
            "test.yaml:7:12: coupling.every_in_pulse: must be an integer >= 1, got 0");
  EXPECT_EQ(error_of("coupling: {every: 4, every_in_pulse: 5}\n"),
            "test.yaml:7:22: coupling.every_in_pulse: must be <= coupling.every (4), got 5");
  EXPECT_EQ(error_of("coupling: {pulse_lead: -1.0e-4}\n"),
            "test.yaml:7:12: coupling.pulse_lead: must be >= 0, got -1.0e-4");
  EXPECT_EQ(error_of("coupling: {pulse_tail: soon}\n"),
            "test.yaml:7:12: coupling.pulse_tail: expected a number, got 'soon'");
}

// The error-controlled step's tolerance (fluid_step_policy.hpp): default, round trip, range [0, 1).
TEST(CouplingKeys, LoadToleranceHasADefaultSurvivesTheResolvedYamlAndNamesBadValues) {
  EXPECT_EQ(parse_scenario(kBase, "test.yaml").coupling.load_tolerance, 2.0e-2);
  const auto s = parse_scenario(kBase + "coupling: {every: 15, load_tolerance: 5.0e-3}\n", "test.yaml");
  EXPECT_EQ(s.coupling.load_tolerance, 5.0e-3);
  EXPECT_EQ(parse_scenario(s.resolved_yaml, "test.yaml").coupling, s.coupling);
  EXPECT_EQ(parse_scenario(kBase + "coupling: {load_tolerance: 0}\n", "test.yaml").coupling.load_tolerance, 0.0);
  EXPECT_EQ(error_of("coupling: {load_tolerance: -1.0e-3}\n"),
            "test.yaml:7:12: coupling.load_tolerance: must be in [0, 1), got -1.0e-3");
  EXPECT_EQ(error_of("coupling: {load_tolerance: 1}\n"),
            "test.yaml:7:12: coupling.load_tolerance: must be in [0, 1), got 1");
  EXPECT_EQ(error_of("coupling: {load_tolerance: tight}\n"),
            "test.yaml:7:12: coupling.load_tolerance: expected a number, got 'tight'");
}

}  // namespace
}  // namespace cosim::scenario
