// The shared driver of the solver-side wire harnesses (fuzz_wire_dem, fuzz_wire_fluid): the bytes a solver
// receives from the coupler -> wire::decode (a WireError is a rejection) -> a Hello's scenario through
// parse_scenario (a ScenarioError is a rejection) -> `then` with the decoded message, for what the solver does
// with it beyond that. Any other exception, a crash or a sanitizer report is a finding.
#pragma once

#include "cosim/scenario/loader.hpp"
#include "cosim/wire/codec.hpp"
#include "cosim/wire/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace cosim::fuzzing {

template <class Then>
int receive_as_solver(const std::uint8_t* data, std::size_t size, Then&& then) {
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
    return 0;
  }
  then(message);
  return 0;
}

}  // namespace cosim::fuzzing
