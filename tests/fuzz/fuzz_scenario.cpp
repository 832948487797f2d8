// libFuzzer harness: scenario text (and --set overrides) -> parse_scenario, the validated Scenario.
// Input: YAML text; each line "#set key.path=value" (a YAML comment, so seeds stay valid files) is also passed
// as an override, in order. Expected: a Scenario or a ScenarioError. A finding: a crash, a sanitizer report, a
// leak, any other exception, or a resolved scenario that does not load again to the same resolved text (every
// output file stores resolved_yaml and `particles.from` / restarts read it back).
#include "cosim/scenario/loader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

std::vector<std::string> overrides_in(std::string_view text) {
  constexpr std::string_view kPrefix = "#set ";
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    if (line.substr(0, kPrefix.size()) == kPrefix) out.emplace_back(line.substr(kPrefix.size()));
    begin = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto overrides = overrides_in(text);
  // Relative particles.from paths resolve against the scenarios folder, so seeds may name the shipped packings.
  const std::string source = std::string(COSIM_SOURCE_DIR) + "/scenarios/fuzz.yaml";
  std::string resolved;
  try {
    resolved = cosim::scenario::parse_scenario(text, source, overrides).resolved_yaml;
  } catch (const cosim::scenario::ScenarioError&) {
    return 0;  // rejected with a message: expected
  }
  try {
    const auto again = cosim::scenario::parse_scenario(resolved, source).resolved_yaml;
    if (again != resolved) {
      std::fprintf(stderr, "resolved scenario changed on reload:\n--- first\n%s\n--- reloaded\n%s\n",
                   resolved.c_str(), again.c_str());
      std::abort();
    }
  } catch (const cosim::scenario::ScenarioError& e) {
    std::fprintf(stderr, "resolved scenario does not load again: %s\n--- resolved\n%s\n", e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
