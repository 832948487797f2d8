// libFuzzer harness: bytes received by `fluid serve` from the coupler -> wire::decode -> the checks the fluid
// relies on (fluid/app/serve.cpp): Hello -> parse_scenario; Setup, StepRequest, FrameRequest -> decoded and
// validated. Meshing a fuzzed Setup (CGAL, up to seconds per input) is not fuzzed here. Expected: WireError /
// ScenarioError. A finding: a crash, a sanitizer report, a leak, any other exception.
#include "cosim/scenario/loader.hpp"
#include "cosim/wire/codec.hpp"
#include "cosim/wire/errors.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cosim;
  wire::Message message;
  try {
    message = wire::decode(std::string_view(reinterpret_cast<const char*>(data), size), "coupler");
  } catch (const wire::WireError&) {
    return 0;
  }
  if (const auto* hello = std::get_if<wire::Hello>(&message)) {
    try {
      (void)scenario::parse_scenario(hello->scenario_yaml, hello->scenario_name);
    } catch (const scenario::ScenarioError&) {
    }
  }
  return 0;
}
