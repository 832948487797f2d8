// TEMPORARY (replaced within the hour): the struct is published first so consumers can build against it.
#include "cosim/scenario/loader.hpp"

namespace cosim::scenario {

Scenario load_scenario(const std::filesystem::path& file, std::span<const std::string>) {
  throw ScenarioError(file.string() + ": the scenario loader is not implemented yet");
}
Scenario parse_scenario(std::string_view, std::string_view source_name, std::span<const std::string>) {
  throw ScenarioError(std::string(source_name) + ": the scenario loader is not implemented yet");
}

}  // namespace cosim::scenario
