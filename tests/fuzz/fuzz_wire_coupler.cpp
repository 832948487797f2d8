// libFuzzer harness: bytes received by the coupler from a solver -> wire::decode -> for a DEM Setup, the cores
// the coupler sends the fluid (coupler::cores_of, outlines scaled about their centroids). Expected: WireError. A finding: a crash, a sanitizer report, a leak, any other exception.
#include "cosim/coupler/coupled_run.hpp"
#include "cosim/wire/codec.hpp"
#include "cosim/wire/errors.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cosim;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  wire::Message message;
  try {
    message = wire::decode(bytes, "dem");
  } catch (const wire::WireError&) {
    return 0;
  }
  if (const auto* setup = std::get_if<wire::Setup>(&message)) (void)coupler::cores_of(*setup, 0.8);
  return 0;
}
