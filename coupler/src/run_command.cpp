#include "cosim/coupler/run_command.hpp"

#include "cosim/coupler/coupled_checkpoint.hpp"
#include "cosim/coupler/coupled_run.hpp"
#include "cosim/coupler/run_recorder.hpp"
#include "cosim/coupler/solver_link.hpp"
#include "cosim/output/continue_command.hpp"
#include "cosim/output/stop_signals.hpp"
#include "cosim/output/progress.hpp"
#include "cosim/output/run_file.hpp"
#include "cosim/output/run_paths.hpp"
#include "cosim/output/summary.hpp"
#include "cosim/scenario/endpoint.hpp"
#include "cosim/scenario/files_read.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/wire/curve.hpp"
#include "cosim/wire/socket_folder.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <unistd.h>

namespace cosim::coupler {
namespace {

using Clock = std::chrono::steady_clock;

/// The run's recorder, made by `open` (which creates the run file) when the coupled run reports the DEM's Setup:
/// only once every solver has accepted its Setup (RunObserver::on_setup), so a run a solver refuses creates no run
/// file and leaves an existing one (--force) as it was.
class RecorderOnceSetUp final : public RunObserver {
 public:
  explicit RecorderOnceSetUp(std::function<RunRecorder&()> open) : open_(std::move(open)) {}
  void on_setup(const wire::Setup& dem_setup) override {
    recorder_ = &open_();
    recorder_->on_setup(dem_setup);
  }
  /// @pre on_setup was called (CoupledRun reports states only after it).
  bool frame_due(std::uint64_t step, double time, bool last) const override {
    return recorder_->frame_due(step, time, last);
  }
  void on_state(const StepState& state, const wire::FluidFrame* fluid_frame) override {
    recorder_->on_state(state, fluid_frame);
  }

 private:
  std::function<RunRecorder&()> open_;
  RunRecorder* recorder_ = nullptr;
};

/// Where the coupler connects for a solver that binds `bound`: a tcp wildcard host is reached on loopback;
/// inproc:// cannot reach another process.
std::string connect_uri(const scenario::Endpoint& bound, const std::string& role) {
  if (bound.transport == scenario::EndpointTransport::inproc)
    throw std::invalid_argument("coupling." + role + "_endpoint: " + bound.uri +
                                ": inproc:// endpoints cannot reach a solver process; use ipc:// or tcp://");
  if (bound.transport == scenario::EndpointTransport::tcp && (bound.address == "*" || bound.address == "0.0.0.0"))
    return "tcp://127.0.0.1:" + std::to_string(bound.port);
  return bound.uri;
}

/// CURVE keys of a run (coupling.curve_keys, docs/reliability.md "Security"): the coupler's key pair and, per
/// solver, its public key; all read, and the secret files of the solvers to start checked, before anything starts.
struct CurveKeys {
  std::filesystem::path folder;
  wire::CurveKeyPair coupler;
  std::map<std::string, std::string> server_keys;  ///< role -> public key
};

/// `roles`: (role, whether the coupler starts that solver itself).
CurveKeys read_curve_keys(const std::filesystem::path& folder, const std::vector<std::pair<std::string, bool>>& roles) {
  wire::require_curve();
  CurveKeys keys;
  keys.folder = folder;
  keys.coupler = wire::read_curve_secret_key(folder / "coupler.key_secret");
  (void)wire::read_curve_public_key(folder / "coupler.key");  // handed to the solvers the coupler starts
  for (const auto& [role, spawned] : roles) {
    keys.server_keys[role] = wire::read_curve_public_key(folder / (role + ".key"));
    if (spawned) {
      const auto own = wire::read_curve_secret_key(folder / (role + ".key_secret"));
      if (own.public_key != keys.server_keys[role])
        throw std::invalid_argument((folder / (role + ".key")).string() + ": not the public key of " +
                                    (folder / (role + ".key_secret")).string());
    }
  }
  return keys;
}

/// The options of the channel to one solver: the size limit and, under CURVE, the keys.
wire::ChannelOptions channel_options(const std::string& role, const scenario::Coupling& coupling,
                                     const std::optional<CurveKeys>& keys) {
  wire::ChannelOptions o;
  o.max_message_bytes = static_cast<std::size_t>(coupling.max_message_bytes);
  o.curve_setting = "coupling.curve_keys";
  if (keys) o.curve = wire::CurveOptions{keys->coupler, keys->server_keys.at(role), {}};
  return o;
}

/// Starts (or connects to) one solver.
std::unique_ptr<SolverLink> open_solver(const std::string& role, const std::optional<std::string>& external_endpoint,
                                        const std::optional<scenario::Endpoint>& scenario_endpoint,
                                        const std::optional<std::string>& executable, const std::string& default_name,
                                        const scenario::Coupling& coupling, const std::optional<CurveKeys>& keys,
                                        const wire::PrivateSocketFolder& sockets, StopSignals* stop) {
  const auto timeout = std::chrono::milliseconds(static_cast<long>(coupling.timeout * 1000.0));
  if (external_endpoint) {
    spdlog::info("{}: connecting to the solver serving at {}{}", role, *external_endpoint, keys ? " (CURVE)" : "");
    return std::make_unique<SolverLink>(role, *external_endpoint, std::nullopt, timeout, stop,
                                        channel_options(role, coupling, keys));
  }
  const std::string endpoint = scenario_endpoint ? scenario_endpoint->uri : sockets.endpoint(role);
  const std::string connect_to = scenario_endpoint ? connect_uri(*scenario_endpoint, role) : endpoint;
  const std::filesystem::path program = executable ? std::filesystem::path(*executable) : sibling_executable(default_name);
  // The solver's idle timeout must outlast the longest wait on the other solver: use 10 coupler timeouts.
  std::vector<std::string> args = {"serve", endpoint, "--parent-pid", std::to_string(::getpid()),
                                   "--idle-timeout", std::to_string(10.0 * coupling.timeout),
                                   "--max-message-bytes", std::to_string(coupling.max_message_bytes)};
  if (keys) {
    for (const std::string& arg : {std::string("--curve-secret"), (keys->folder / (role + ".key_secret")).string(),
                                   std::string("--curve-allow"), (keys->folder / "coupler.key").string()})
      args.push_back(arg);
  }
  auto process = SolverProcess::spawn(program, args, role);
  spdlog::info("{}: started {} (pid {}) serving at {}{}", role, program.string(), process.pid(), endpoint,
               keys ? " (CURVE)" : "");
  return std::make_unique<SolverLink>(role, connect_to, std::move(process), timeout, stop,
                                      channel_options(role, coupling, keys));
}

std::string default_fluid_program(const scenario::Scenario& s) {
  return s.coupling.fluid_solver == scenario::FluidSolver::drag_law ? "drag_fluid" : "fluid";
}

std::string where(const CoupledRun& run) {
  char text[96];
  // DEM steps taken, the counter the DEM's own diagnoses use too (a blow-up "at step N+j" of the request after step N).
  std::snprintf(text, sizeof text, "DEM step %llu (t = %.6g s)", static_cast<unsigned long long>(run.step()), run.time());
  return text;
}


/// The time loop from the current state to the end time, with periodic checkpoints and the end checkpoint.
/// @throws StopRequested between two coupled steps on SIGINT/SIGTERM (or from a wait, see SolverLink).
void run_to_the_end(CoupledRun& run, RunRecorder& recorder, const RunCommand& command, const scenario::Scenario& scenario,
                    StopSignals& stop) {
  std::optional<CheckpointSchedule> checkpoints;
  if (command.checkpoint) checkpoints.emplace(command.checkpoint_every.value_or(0.0), run.time(), run.dt());
  // A coupled step costs milliseconds to seconds: the clock is read at every step (redraws by time, 0.2 s).
  output::ProgressOptions every_step;
  every_step.check_every = 1;
  output::ProgressReporter progress(run.dem_setup().end_time, every_step);
  while (!run.finished()) {
    if (const auto signal = stop.pending()) throw StopRequested(*signal, StopRequested::Where::between_steps);
    run.advance();
    progress.update(run.time(), static_cast<std::int64_t>(run.step()));
    if (checkpoints && checkpoints->due(run.time())) {
      write_coupled_checkpoint(*command.checkpoint, run, recorder, scenario.resolved_yaml);
      checkpoints->written(run.time());
    }
  }
  progress.finish(run.time(), static_cast<std::int64_t>(run.step()));
  if (command.checkpoint) write_coupled_checkpoint(*command.checkpoint, run, recorder, scenario.resolved_yaml);
}

/// A signal between two coupled steps: the final frame and series row of the current state, its checkpoint
/// (with --checkpoint; after the frame, so the checkpoint's output phase has it), then the solvers are shut down.
/// Returns false if the checkpoint could not be written.
bool stop_between_steps(CoupledRun& run, RunRecorder& recorder, const RunCommand& command,
                        const scenario::Scenario& scenario, const StopRequested& signal) {
  spdlog::warn("{} at {}: writing its frame{}, stopping the solvers", signal.what(), where(run),
               command.checkpoint ? " and a checkpoint" : "");
  bool written = true;
  try {
    run.report_last_state();
    if (command.checkpoint) {
      write_coupled_checkpoint(*command.checkpoint, run, recorder, scenario.resolved_yaml);
      spdlog::warn("checkpoint written at {}; continue with: {}", where(run),
                   output::continue_command("coupler", command.scenario_file, command.overrides, *command.checkpoint));
    }
  } catch (const std::exception& failure) {
    spdlog::error("{}: {}", command.checkpoint ? "no checkpoint written" : "no final frame written", failure.what());
    written = false;
  }
  run.shut_down();
  return written;
}
}  // namespace

int run(const RunCommand& command) {
  const auto wall_start = Clock::now();
  StopSignals stop;  // first: every thread started from here on (ZeroMQ's) inherits the blocked mask

  scenario::Scenario scenario;
  std::optional<CurveKeys> curve_keys;
  std::optional<CouplerCheckpoint> restart;
  try {
    if (command.checkpoint_every && !(*command.checkpoint_every > 0.0))
      throw std::invalid_argument("--checkpoint-every must be > 0 s, got " + std::to_string(*command.checkpoint_every));
    if (command.checkpoint_every && !command.checkpoint)
      throw std::invalid_argument("--checkpoint-every needs --checkpoint FILE");
    scenario = scenario::load_scenario(command.scenario_file, command.overrides);
    if (command.restart) {
      restart = read_coupler_checkpoint(*command.restart);
      if (restart->scenario_yaml != scenario.resolved_yaml)
        spdlog::warn("{}: the scenario differs from the one the checkpoint was written with", command.restart->string());
    }
    // Endpoints that cannot work are bad input too: found before any file or process is created.
    if (scenario.coupling.dem_endpoint) connect_uri(*scenario.coupling.dem_endpoint, "dem");
    if (scenario.coupling.fluid_endpoint) connect_uri(*scenario.coupling.fluid_endpoint, "fluid");
    // Solvers started elsewhere: a network endpoint needs CURVE keys, as one in the scenario does.
    for (const auto& [option, endpoint] : {std::pair{"--dem-endpoint", command.dem_endpoint},
                                           std::pair{"--fluid-endpoint", command.fluid_endpoint}}) {
      if (endpoint && !scenario.coupling.curve_keys && !wire::is_local_endpoint(*endpoint))
        throw std::invalid_argument(std::string(option) + " " + *endpoint +
                                    " is reachable from the network; without CURVE keys only ipc:// and tcp on "
                                    "127.0.0.0/8, [::1] or localhost are allowed: set coupling.curve_keys (a "
                                    "folder made by `coupler keygen`)");
    }
    if (scenario.coupling.curve_keys) {
      std::vector<std::pair<std::string, bool>> roles = {{"dem", !command.dem_endpoint}};
      if (scenario.fluid) roles.emplace_back("fluid", !command.fluid_endpoint);
      curve_keys = read_curve_keys(*scenario.coupling.curve_keys, roles);
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  const bool wet = scenario.fluid.has_value();
  const auto output_path = command.output.value_or(scenario.output.file);

  output::RunFileOptions file_options;
  file_options.overwrite = command.force ? output::OverwritePolicy::kOverwrite : output::OverwritePolicy::kRefuse;
  file_options.xdmf = scenario.output.xdmf;
  try {
    output::check_run_paths(output::program_run_paths(output_path, command.output.has_value(), file_options.xdmf,
                                                      command.checkpoint, command.restart, scenario::files_read(scenario)),
                            file_options.overwrite);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }

  std::optional<output::RunFile> file;
  std::optional<RunRecorder> recorder;
  // The run file is created (or, with --force, replaced) only once every solver has accepted its Setup.
  RecorderOnceSetUp observer([&]() -> RunRecorder& {
    file.emplace(output::RunFile::create(output_path, "coupler", scenario.resolved_yaml, file_options));
    return recorder.emplace(*file, scenario, wet, wet && scenario.coupling.fluid_solver == scenario::FluidSolver::fem);
  });
  std::optional<wire::PrivateSocketFolder> sockets;  // before the solvers: removed after they have ended
  std::unique_ptr<SolverLink> dem, fluid;
  std::optional<CoupledRun> run;
  int exit_code = kExitOk;
  try {
    const auto& c = scenario.coupling;
    sockets.emplace();
    dem = open_solver("dem", command.dem_endpoint, c.dem_endpoint, c.dem_executable, "dem", c, curve_keys, *sockets,
                      &stop);
    if (wet)
      fluid = open_solver("fluid", command.fluid_endpoint, c.fluid_endpoint, c.fluid_executable,
                          default_fluid_program(scenario), c, curve_keys, *sockets, &stop);
    run.emplace(scenario, *dem, fluid.get(), observer);
    if (restart) {
      run->resume(*command.restart, restart->run);
      recorder->resume(restart->output);
      spdlog::info("restarting from {} at {}", command.restart->string(), where(*run));
    } else {
      run->start();
    }
    run_to_the_end(*run, *recorder, command, scenario, stop);
    run->shut_down();
  } catch (const StopRequested& e) {
    exit_code = output::exit_code_for_signal(e.signal_number());  // 130 for SIGINT, 143 for SIGTERM
    if (run && recorder && e.between_steps()) {
      if (!stop_between_steps(*run, *recorder, command, scenario, e)) exit_code = kExitSolverFailed;
    } else {
      spdlog::warn("{} at {}, waiting for a solver that did not answer within {:.3g} s: ending the solvers; the "
                   "output keeps every finished frame", e.what(), run ? where(*run) : std::string("start-up"),
                   std::chrono::duration<double>(output::kStopGrace).count());
      if (dem) dem->kill();
      if (fluid) fluid->kill();
    }
  } catch (const std::exception& e) {
    spdlog::error("{}{}", run ? where(*run) + ": " : std::string(), e.what());
    // The run file or a checkpoint could not be written (a full disk): the run file keeps every committed frame.
    exit_code = dynamic_cast<const output::OutputError*>(&e) != nullptr ? kExitOutputFailed : kExitSolverFailed;
    if (dem) dem->kill();
    if (fluid) fluid->kill();
  }
  try {
    if (file) file->close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    if (exit_code == kExitOk) exit_code = kExitOutputFailed;
  }

  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  output::RunSummary summary;
  summary.program = "coupler";
  summary.output_path = output_path.string();
  summary.wall_time = wall;
  if (run) {
    summary.steps = static_cast<std::int64_t>(run->step());
    summary.simulated_time = run->time();
    summary.particles = static_cast<std::int64_t>(run->states().size());
    if (recorder && recorder->last_com()) summary.final_com = recorder->last_com();
    const auto& s = run->seconds();
    summary.extra["seconds"] = {{"total", wall},
                                {"dem", s.dem},
                                {"fluid", s.fluid},
                                {"mesh", s.mesh},
                                {"messaging", s.messaging},
                                {"fluid_assemble", s.fluid_assemble},
                                {"fluid_factor", s.fluid_factor},
                                {"fluid_solve", s.fluid_solve}};
    summary.extra["fluid_factorizations"] = run->fluid_factorizations();
    summary.extra["fluid_krylov_iterations"] = run->fluid_krylov_iterations();
    summary.extra["fluid_steps"] = run->fluid_steps();
    summary.extra["remeshes"] = run->remeshes();
    summary.extra["coupling_every"] = scenario.coupling.every;
    summary.extra["dem_requests"] = run->dem_requests();
    summary.extra["threads"] = {{"dem", run->dem_threads()}, {"fluid", run->fluid_threads()}};
    if (scenario.coupling.scheme == scenario::CouplingScheme::implicit_iterated) {
      const auto& c = run->iteration_counts();
      summary.extra["implicit"] = {{"steps", c.steps}, {"iterations", c.iterations},
                                   {"max_per_step", c.max_per_step}, {"last_omega", c.last_omega}};
    }
    summary.extra["exit_code"] = exit_code;
  }
  if (command.json)
    std::cout << output::summary_json_line(summary) << std::endl;
  else if (exit_code == kExitOk)
    spdlog::info("{}", output::summary_paragraph(summary));
  return exit_code;
}

}  // namespace cosim::coupler
