// `fluid serve ENDPOINT [--parent-pid P] [--idle-timeout S]`: the moving-domain fluid (cosim::fluid::PoreFlow) as
// a solver process of the coupler, speaking cosim.proto (docs/coupling.md).
#pragma once

namespace CLI { class App; }

namespace cosim::fluid::app {

void register_serve_command(CLI::App& app);

}  // namespace cosim::fluid::app
