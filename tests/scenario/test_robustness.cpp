// Damaged input never escapes as anything but a ScenarioError located "<file>:<line>:<column>: ...", and
// whatever still parses has a resolved YAML that parses back to the same Scenario.
#include <gtest/gtest.h>

#include <regex>

#include "scenario_test_support.hpp"

namespace cosim::scenario {
namespace {

// Parses `yaml`; fails the test on any exception other than a located ScenarioError.
void expect_clean_outcome(const std::string& yaml, const std::string& what_was_done) {
  static const std::regex kLocated(R"(^damaged\.yaml:[0-9]+:[0-9]+: .+)");
  try {
    const Scenario s = parse_scenario(yaml, "damaged.yaml", {});
    const Scenario again = parse_scenario(s.resolved_yaml, "damaged.yaml", {});
    EXPECT_EQ(again, s) << what_was_done << "\n" << s.resolved_yaml;
  } catch (const ScenarioError& error) {
    EXPECT_TRUE(std::regex_match(error.what(), kLocated)) << what_was_done << ": " << error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << what_was_done << ": escaped as " << typeid(error).name() << ": " << error.what();
  }
}

TEST(ScenarioRobustness, EveryOneCharacterDeletion) {
  for (std::size_t i = 0; i < test::kFull.size(); ++i) {
    std::string yaml = test::kFull;
    yaml.erase(i, 1);
    expect_clean_outcome(yaml, "deleted character " + std::to_string(i));
  }
}

TEST(ScenarioRobustness, InsertedYamlPunctuation) {
  for (std::size_t i = 0; i < test::kFull.size(); i += 5) {
    for (const char* inserted : {":", "[", "{", "\"", "\n", "&a", "!!str "}) {
      std::string yaml = test::kFull;
      yaml.insert(i, inserted);
      expect_clean_outcome(yaml, "inserted '" + std::string(inserted) + "' at " + std::to_string(i));
    }
  }
}

}  // namespace
}  // namespace cosim::scenario
