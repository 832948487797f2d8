// The scenario files shipped in scenarios/ and the complete example of scenarios/README.md are valid.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cosim/scenario/loader.hpp"
#include "scenario_test_support.hpp"

namespace cosim::scenario {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(COSIM_SOURCE_DIR) / "scenarios";

std::string read_text(const std::filesystem::path& file) {
  std::ifstream stream(file);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

// A `particles.from` packing is the product of a `dem prepare` run, not a shipped file: such a scenario is
// checked with its `from` pointed at an empty stand-in (only the file's existence is checked when loading).
bool reads_particles_from_a_file(const std::filesystem::path& file) {
  const YAML::Node root = YAML::LoadFile(file.string());
  return root.IsMap() && root["particles"].IsMap() && root["particles"]["from"].IsDefined();
}

TEST(ShippedScenarios, EveryFileInScenariosLoads) {
  const test::TemporaryFolder folder;
  const std::filesystem::path stand_in = folder.write("packing.h5", "");
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    std::vector<std::string> overrides;
    if (reads_particles_from_a_file(entry.path())) overrides.push_back("particles.from=" + stand_in.string());
    try {
      (void)load_scenario(entry.path(), overrides);
    } catch (const ScenarioError& error) {
      ADD_FAILURE() << error.what();
    }
  }
  if (count == 0) GTEST_SKIP() << "no scenario files in " << kScenarios;
}

// The README's complete example sits between the markers "<!-- complete example -->" and the closing fence.
TEST(ShippedScenarios, TheReadmeExampleLoadsWithEverySection) {
  const std::string readme = read_text(kScenarios / "README.md");
  const std::string marker = "<!-- complete example -->\n```yaml\n";
  const auto begin = readme.find(marker);
  ASSERT_NE(begin, std::string::npos) << "marker missing in scenarios/README.md";
  const auto end = readme.find("```", begin + marker.size());
  ASSERT_NE(end, std::string::npos);
  const std::string example = readme.substr(begin + marker.size(), end - begin - marker.size());
  // Generated particles, so that no packing file is needed.
  const Scenario s = parse_scenario(example, (kScenarios / "example.yaml").string(), {});
  EXPECT_TRUE(s.tapping.has_value());
  EXPECT_TRUE(s.fluid.has_value());
  EXPECT_TRUE(s.output.window.has_value());
  EXPECT_TRUE(std::holds_alternative<Generate>(s.particles));
}

// Every key the loader writes into a resolved scenario is documented in scenarios/README.md, as `key` in the
// table of its section (or `parent.key` for nested keys such as `newton.tolerance`). Sections are documented
// by their keys.
void collect_keys(const YAML::Node& node, const std::string& parent, std::vector<std::string>& keys) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!entry.second.IsMap()) keys.push_back(parent.empty() ? key : parent + "." + key);  // a section: its keys
      collect_keys(entry.second, key, keys);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) collect_keys(item, parent, keys);
  }
}

TEST(ShippedScenarios, EveryKeyIsDocumentedInTheReadme) {
  const std::string readme = read_text(kScenarios / "README.md");
  const test::TemporaryFolder folder;
  const std::string from = "particles={from: " + folder.write("p.h5", "").string() + "}";
  const std::string generate = "particles={generate: {count: 1, length_scale: 1e-3, corners: [5, 9], spacing: 1e-2}}";
  std::vector<std::string> keys;
  for (const std::string& particles : {std::string("time.end=1"), from, generate}) {
    const Scenario s = parse_scenario(test::kFull, "full.yaml", std::vector<std::string>{particles});
    collect_keys(YAML::Load(s.resolved_yaml), "", keys);
  }
  ASSERT_GT(keys.size(), 50u);
  for (const std::string& key : keys) {
    const std::string last = key.substr(key.find('.') == std::string::npos ? 0 : key.find('.') + 1);
    EXPECT_TRUE(readme.find("`" + key + "`") != std::string::npos || readme.find("`" + last + "`") != std::string::npos)
        << "scenarios/README.md does not document `" << key << "`";
  }
}

}  // namespace
}  // namespace cosim::scenario
