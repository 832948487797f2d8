// coupler run SCENARIO.yaml [--out FILE.h5] [--set key=value]... [--force] [--json]
//             [--dem-endpoint E] [--fluid-endpoint E] [--log-level L]
// Runs the DEM (and the fluid, if the scenario has a fluid section) as child processes coupled over
// cosim.proto; see docs/coupling.md. Exit codes: 0 ok, 1 a solver failed, 2 bad input, 130 interrupted.
#include "cosim/coupler/run_command.hpp"
#include "cosim/output/logging.hpp"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"coupler: coupled DEM-fluid runs of polygonal granular matter over ZeroMQ/Protobuf"};
  app.require_subcommand(1);
  std::string log_level = "info";

  cosim::coupler::RunCommand command;
  auto* run = app.add_subcommand("run", "run a scenario");
  run->add_option("scenario", command.scenario_file, "scenario file (YAML)")->required();
  run->add_option("--out", command.output, "output HDF5 file (default: output.file of the scenario)");
  run->add_option("--set", command.overrides, "override a scenario value: key.path=value (repeatable)");
  run->add_flag("--force", command.force, "replace an existing output file");
  run->add_flag("--json", command.json, "print a one-line JSON summary on stdout");
  run->add_option("--dem-endpoint", command.dem_endpoint, "connect to `dem serve E` started elsewhere");
  run->add_option("--fluid-endpoint", command.fluid_endpoint, "connect to `fluid serve E` started elsewhere");
  run->add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off");
  CLI11_PARSE(app, argc, argv);

  try {
    cosim::output::setup_logging("coupler", cosim::output::parse_log_level(log_level));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coupler: --log-level: %s\n", e.what());
    return cosim::coupler::kExitBadInput;
  }
  return cosim::coupler::run(command);
}
