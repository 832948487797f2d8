// `dem serve ENDPOINT [--parent-pid P] [--idle-timeout S]`: the DEM (cosim::dem::Simulation) as a solver process
// of the coupler, speaking cosim.proto (docs/coupling.md).
#pragma once

namespace CLI { class App; }

namespace cosim::dem::app {

/// Adds the `serve` subcommand; its exit code is stored in `exit_code` (0 after a Shutdown, 1 on failure).
void register_serve_command(CLI::App& app, int& exit_code);

}  // namespace cosim::dem::app
