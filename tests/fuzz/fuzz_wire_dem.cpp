// libFuzzer harness: bytes received by `dem serve` from the coupler -> wire::decode -> what the DEM does with
// them (dem/app/serve.cpp): Hello -> parse_scenario of the scenario it carries; StepRequest -> its loads applied
// to the 60-particle packing of scenarios/default.yaml and two Gear steps. Expected: WireError / ScenarioError
// (rejected), BlowUpError (a load that explodes the packing is diagnosed), std::invalid_argument from
// set_external_loads for a wrong count. A finding: a crash, a sanitizer report (e.g. an infinite position cast
// to a cell index), a leak, any other exception.
#include "cosim/dem/from_scenario.hpp"
#include "cosim/dem/simulation.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/wire/codec.hpp"
#include "cosim/wire/errors.hpp"
#include "solver_receiver.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace {

using namespace cosim;

/// The packing every StepRequest is applied to (copied per input, so inputs do not depend on each other).
const dem::Simulation& packing() {
  static const dem::Simulation sim = [] {
    const auto s = scenario::load_scenario(std::string(COSIM_SOURCE_DIR) + "/scenarios/default.yaml");
    return dem::Simulation(dem::particles_from(s), dem::parameters_from(s));
  }();
  return sim;
}

void apply(const wire::StepRequest& request) {
  dem::Simulation sim = packing();
  if (!request.loads.empty()) {
    std::vector<Eigen::Vector2d> forces;
    std::vector<double> torques;
    for (const auto& load : request.loads) {
      forces.push_back(load.force);
      torques.push_back(load.torque);
    }
    try {
      sim.set_external_loads(forces, torques);
    } catch (const std::invalid_argument&) {
      return;  // the server rejects a wrong count before this; the library must too
    }
  }
  try {
    sim.step();
    sim.step();
  } catch (const dem::BlowUpError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  packing();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzzing::receive_as_solver(data, size, [](const wire::Message& message) {
    if (const auto* request = std::get_if<wire::StepRequest>(&message)) apply(*request);
  });
}
