// libFuzzer harness: bytes received by `fluid serve` from the coupler -> wire::decode -> the checks the fluid
// relies on (fluid/app/serve.cpp): Hello -> parse_scenario; Setup, StepRequest, FrameRequest -> decoded and
// validated. Meshing a fuzzed Setup (CGAL, up to seconds per input) is not fuzzed here. Expected: WireError /
// ScenarioError. A finding: a crash, a sanitizer report, a leak, any other exception.
#include "solver_receiver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cosim::fuzzing::receive_as_solver(data, size, [](const cosim::wire::Message&) {});
}
