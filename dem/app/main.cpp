// `dem`: the polygonal DEM of the paper's Sec. 2 as a standalone program (dry runs).
//
//   dem run scenarios/default.yaml                 # run a scenario, write its HDF5 run file
//   dem prepare scenarios/prepared/wide.yaml       # generate and settle a packing (Sec. 5.1)
//   dem serve ipc:///tmp/dem.sock                  # solver process of the coupler (serve.cpp)
//   dem check scenarios/default.yaml               # validate a scenario, print it resolved
//   dem sidecar run.h5                             # (re)write run.xmf and run.xmf.h5, the XDMF sidecar for ParaView
//
// This file only parses the command line; the commands live in the cosim::dem library (commands.hpp).
#include "cosim/dem/commands.hpp"
#include "serve.hpp"
#include "cosim/version.hpp"

#include <CLI/CLI.hpp>

namespace {

void add_common_options(CLI::App& command, cosim::dem::CommandOptions& options) {
  command.add_option("scenario", options.scenario, "scenario file (YAML)")->required();
  command.add_option("--out", options.out, "output HDF5 file (default: output.file of the scenario)");
  command.add_option("--set", options.overrides, "override a scenario value, key.path=value (repeatable)");
  command.add_flag("--force", options.force, "replace an existing output file");
  command.add_flag("--json", options.json, "print one line of JSON with the summary on stdout");
  command.add_option("--log-level", options.log_level, "trace, debug, info, warn, error, critical, off");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dem: polygonal discrete element method (area-overlap contacts, Gear BDF2)"};
  app.set_version_flag("--version", cosim::version_line());
  app.require_subcommand(1);
  cosim::dem::CommandOptions run_options, prepare_options;
  int exit_code = 0;
  CLI::App* run = app.add_subcommand("run", "run a scenario and write its HDF5 run file");
  add_common_options(*run, run_options);
  run->add_option("--checkpoint", run_options.checkpoint,
                  "checkpoint file, written every --checkpoint-every s, on SIGINT/SIGTERM and at the end");
  run->add_option("--checkpoint-every", run_options.checkpoint_every, "simulated seconds between checkpoints");
  run->add_option("--restart", run_options.restart, "continue from this checkpoint file (write to a new --out)");
  run->callback([&] { exit_code = cosim::dem::run_command(run_options); });
  CLI::App* prepare = app.add_subcommand("prepare", "generate and settle a packing (paper Sec. 5.1)");
  add_common_options(*prepare, prepare_options);
  prepare->callback([&] { exit_code = cosim::dem::prepare_command(prepare_options); });
  cosim::dem::CommandOptions check_options;
  CLI::App* check = app.add_subcommand("check", "validate a scenario and print it resolved (YAML); writes nothing");
  check->add_option("scenario", check_options.scenario, "scenario file (YAML)")->required();
  check->add_option("--set", check_options.overrides, "override a scenario value, key.path=value (repeatable)");
  check->add_option("--log-level", check_options.log_level, "trace, debug, info, warn, error, critical, off");
  check->callback([&] { exit_code = cosim::dem::check_command(check_options); });
  cosim::dem::SidecarOptions sidecar_options;
  CLI::App* sidecar = app.add_subcommand("sidecar", "(re)write the XDMF sidecar RUN.xmf of a run file, for ParaView");
  sidecar->add_option("run_file", sidecar_options.run_file, "run file (HDF5) of dem, fluid or coupler")->required();
  sidecar->add_flag("--force", sidecar_options.force, "replace an existing sidecar");
  sidecar->add_option("--log-level", sidecar_options.log_level, "trace, debug, info, warn, error, critical, off");
  sidecar->callback([&] { exit_code = cosim::dem::sidecar_command(sidecar_options); });
  cosim::dem::app::register_serve_command(app, exit_code);  // `dem serve` for the coupler (serve.*)
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
