// `fluid run SCENARIO.yaml [--out FILE.h5] [--set key=value]... [--force] [--json]`: a fluid-only run of the
// moving-domain solver (PoreFlow) with the scenario's rigid `holes:` moving at their constant velocities.
// Exit codes: 0 ok, 1 the solver failed, 2 bad input (scenario, holes that cannot be meshed, existing output).
#pragma once

namespace CLI { class App; }

namespace cosim::fluid::app {

void register_run_command(CLI::App& app);

}  // namespace cosim::fluid::app
