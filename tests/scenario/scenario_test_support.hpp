#pragma once
// Helpers shared by the scenario tests: parse inline YAML, expect an exact error, make temporary folders.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cosim/scenario/loader.hpp"

namespace cosim::scenario::test {

/// The what() of the ScenarioError that parsing throws, or "<no error>".
inline std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {},
                            const std::string& source = "test.yaml") {
  try {
    (void)parse_scenario(yaml, source, overrides);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "<no error>";
}

/// A fresh folder under the system temporary folder, removed with the object.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() / ("cosim_scenario_test_" + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `relative` (creating folders) and returns the absolute path.
  std::filesystem::path write(const std::filesystem::path& relative, const std::string& text) const {
    const std::filesystem::path file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

/// A valid minimal scenario: the required keys only, particles given as one square.
inline const std::string kMinimal = R"(time: {end: 0.5}
box: {width: 0.06, height: 0.2}
material: {density: 5000, young: 1.0e6}
particles:
  list:
    - {vertices: [[-0.001, -0.001], [0.001, -0.001], [0.001, 0.001], [-0.001, 0.001]], position: [0.03, 0.01]}
)";

}  // namespace cosim::scenario::test
