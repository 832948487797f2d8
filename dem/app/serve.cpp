// The DEM's side of the coupling: cosim.proto requests -> Simulation (simulation.hpp).
//   Hello        -> build the Simulation from the scenario (exactly as `dem run` does); reply the Handshake
//                   and the Setup: body-frame outlines about the centroid, masses, inertias, dt, initial state
//   StepRequest  -> `substeps` Gear BDF2 steps, the m-th with set_external_loads(loads + (m − 1)·dt·load_slopes)
//                   (only when the request carries loads: a dry run then steps exactly like `dem run`); reply the
//                   states and wall velocities at the new time. With `repeat` (implicit coupling) the state from
//                   before the last request is restored first; it is kept only when coupling.scheme is implicit.
//   CheckpointRequest -> write Simulation::state() into the group /dem of the coupled checkpoint file
//                   (dem::write_state, the layout of `dem run`'s checkpoints), or restore it from there
// A prepared packing (particles.from a `dem prepare` file) continues with its stored springs, as in `dem run`.
#include "serve.hpp"

#include "cosim/dem/checkpoint.hpp"
#include "cosim/dem/from_scenario.hpp"
#include "cosim/dem/recording.hpp"
#include "cosim/output/checkpoint_file.hpp"
#include "cosim/output/logging.hpp"
#include "cosim/dem/simulation.hpp"
#include "cosim/dem/simulation_state.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/scenario/run_length.hpp"
#include "cosim/version.hpp"
#include "cosim/wire/solver_server.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

namespace cosim::dem::app {
namespace {

/// A time in s for a message, 6 significant digits (as the Simulation's own diagnosis writes it).
std::string seconds(double t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

std::vector<wire::WallVelocity> walls_of(const WallVelocities& w) {
  return {{wire::Wall::bottom, w.floor}, {wire::Wall::left, w.left}, {wire::Wall::right, w.right},
          {wire::Wall::top, w.lid}};
}

std::vector<wire::ParticleState> states_of(const Simulation& sim) {
  std::vector<wire::ParticleState> out;
  out.reserve(sim.particles().size());
  std::uint32_t id = 0;
  for (const auto& p : sim.particles()) out.push_back({id++, p.position, p.angle, p.velocity, p.angular_velocity});
  return out;
}

/// The budget as the wire carries it (cosim.proto DemEnergy).
wire::DemEnergy energy_of(const Simulation& sim) {
  const EnergyBudget b = sim.energy_budget();
  return {b.kinetic_translational, b.kinetic_rotational, b.potential,     b.elastic,
          b.tangential_spring,     b.normal_damping,     b.tangential_damping, b.sliding,
          b.wall_work,             b.external_work,      b.contact_model_work, energy_residual(b)};
}

class DemServer final : public wire::SolverBackend {
 public:
  Started start(const wire::Hello& hello) override {
    const auto s = scenario::parse_scenario(hello.scenario_yaml, hello.scenario_name);
    // As `dem run` does (dem/src/commands.cpp): a prepared packing's contact memory and history continue.
    check_particle_source(s);  // a damaged particles.from that crashes libhdf5 is an error naming it
    auto particles = particles_from(s);
    const std::optional<SimulationState> prepared = prepared_state(s);
    if (prepared) adopt_prepared_particles(particles, *prepared);
    sim_.emplace(std::move(particles), parameters_from(s));
    if (prepared) continue_prepared(*sim_, *prepared);
    scenario::check_run_length(s, sim_->dt(), s.time.dt ? "time.dt" : kChosenDt);
    keep_start_state_ = s.coupling.scheme == scenario::CouplingScheme::implicit_iterated;
    wire::Setup setup;
    setup.box = {s.box.width, s.box.height, s.box.lid};
    setup.dt = sim_->dt();
    setup.start_time = sim_->time();
    setup.end_time = s.time.end;
    end_time_ = s.time.end;
    std::uint32_t id = 0;
    for (const auto& p : sim_->particles()) setup.particles.push_back({id++, p.body, p.mass, p.inertia});
    setup.initial = states_of(*sim_);
    setup.walls = walls_of(sim_->wall_velocities(sim_->time()));
    setup.energy = energy_of(*sim_);
    forces_.assign(sim_->particles().size(), Eigen::Vector2d::Zero());
    torques_.assign(sim_->particles().size(), 0.0);

    wire::Handshake h;
    h.solver_name = "cosim-dem";
    h.solver_version = cosim::version_line();
    h.kind = wire::SolverKind::dem;
    h.capabilities.provides_poses = true;
    h.threads = 1;  // the DEM step is serial
    return {h, std::move(setup)};
  }

  wire::StepReply step(const wire::StepRequest& request) override {
    if (!sim_) throw wire::InvalidRequest("StepRequest before Hello");
    const auto t0 = std::chrono::steady_clock::now();
    if (std::abs(request.dt - sim_->dt()) > 1e-12 * sim_->dt())
      throw wire::InvalidRequest("StepRequest dt = " + std::to_string(request.dt) + " s, the DEM steps with dt = " +
                               std::to_string(sim_->dt()) + " s");
    if (!request.loads.empty() && request.loads.size() != forces_.size())
      throw wire::InvalidRequest("StepRequest has loads for " + std::to_string(request.loads.size()) + " of " +
                                 std::to_string(forces_.size()) + " particles");
    // The request starts at the DEM's own time (for a repeat: the start of the step it repeats), within half a step:
    // the cap below is counted from the DEM's clock, so that a hostile time (t = -1e6 s) cannot open it.
    const double own_time = request.repeat && start_state_ ? start_state_->time : sim_->time();
    if (!(std::abs(request.time - own_time) <= 0.5 * sim_->dt()))
      throw wire::InvalidRequest("StepRequest at t = " + seconds(request.time) + " s, the DEM is at t = " +
                                 seconds(own_time) + " s");
    // A request takes at most the steps left to the end time (the last within half a step of it), as the
    // coupler counts them: a bad or hostile substeps (up to 2^32 − 1) must not keep the DEM busy for hours.
    const double steps_left = std::floor((end_time_ - own_time) / sim_->dt() + 0.5);
    if (request.substeps > std::max(1.0, steps_left))
      throw wire::InvalidRequest("StepRequest of " + std::to_string(request.substeps) + " steps from t = " +
                                 std::to_string(request.time) + " s passes the run's end time " +
                                 std::to_string(end_time_) + " s (at most " +
                                 std::to_string(static_cast<long long>(std::max(1.0, steps_left))) + " steps)");
    if (request.repeat) {
      if (!start_state_ || request.step != last_step_)
        throw wire::InvalidRequest("StepRequest repeats step " + std::to_string(request.step) +
                                   (start_state_ ? ", the last step was " + std::to_string(last_step_)
                                                 : ", but no step is kept to repeat (coupling.scheme is not implicit)"));
      sim_->restore(*start_state_);
    } else if (keep_start_state_) {
      start_state_ = sim_->state();
    }
    last_step_ = request.step;
    try {
      take_steps(request);
    } catch (const BlowUpError& e) {
      // One counter in the diagnosis (sub-cycling): DEM steps, as both the coupler (its step N: N DEM steps taken)
      // and the Simulation (step_count) count them; the request after DEM step N takes steps N+1 ... N+k.
      throw BlowUpError("the request for DEM steps " + std::to_string(request.step + 1) + " to " +
                            std::to_string(request.step + request.substeps) + " (t = " + seconds(request.time) +
                            " to " + seconds(request.time + request.substeps * sim_->dt()) + " s) failed: " + e.what(),
                        e.step(), e.particle(), e.suggested_dt());
    }
    wire::StepReply reply;
    reply.step = request.step;
    reply.time = sim_->time();
    reply.states = states_of(*sim_);
    reply.walls = walls_of(sim_->wall_velocities(sim_->time()));
    reply.dem_energy = energy_of(*sim_);
    if (sim_->chattering() && !warned_chattering_) {  // as `dem run` does (recording.cpp): once a run
      spdlog::warn("{}", chattering_warning(*sim_->chattering(), sim_->chattering_contacts(), sim_->dt()));
      warned_chattering_ = true;
    }
    reply.seconds.compute = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return reply;
  }

  wire::CheckpointDone checkpoint(const wire::CheckpointRequest& request) override {
    if (!sim_) throw wire::InvalidRequest("CheckpointRequest before Hello");
    if (!request.restore) {
      output::H5File file = output::open_checkpoint_for_writing(request.path);
      write_state(file, kGroup, sim_->state());
      file.close();
      return {request.path, sim_->time()};
    }
    SimulationState state;
    try {
      state = read_checkpoint_state(request.path, kGroup);
    } catch (const output::OutputError& e) {
      throw wire::InvalidRequest(e.what());
    }
    if (state.step_count < 0 || static_cast<std::uint64_t>(state.step_count) != request.next_step)
      throw wire::InvalidRequest(request.path + ": the DEM state is at step " + std::to_string(state.step_count) +
                                 ", the coupler continues with step " + std::to_string(request.next_step));
    try {
      sim_->restore(state);  // another dt, particle count or body is refused, and nothing changes
    } catch (const std::invalid_argument& e) {
      throw wire::InvalidRequest(request.path + ": " + e.what());
    }
    start_state_.reset();  // a restart continues between two steps: there is nothing to repeat
    return {request.path, sim_->time()};
  }

 private:
  /// The request's Gear steps, the m-th (from 0) with the loads + m·dt·slopes.
  void take_steps(const wire::StepRequest& request) {
    for (std::uint32_t m = 0; m < request.substeps; ++m) {
      if (!request.loads.empty()) {
        const double s = m * sim_->dt();  // the m-th step (from 0) applies loads + s·slopes
        for (std::size_t i = 0; i < forces_.size(); ++i) {
          forces_[i] = request.loads[i].force;
          torques_[i] = request.loads[i].torque;
          if (!request.load_slopes.empty()) {
            forces_[i] += s * request.load_slopes[i].force;
            torques_[i] += s * request.load_slopes[i].torque;
          }
        }
        sim_->set_external_loads(forces_, torques_);
      }
      sim_->step();  // BlowUpError names the step, particle and a smaller dt: it reaches the coupler as an Error
    }
  }

  static constexpr const char* kGroup = "/dem";  ///< this solver's group in a coupled checkpoint
  std::optional<Simulation> sim_;
  double end_time_ = 0.0;                     ///< s, the scenario's time.end
  bool keep_start_state_ = false;             ///< implicit coupling: steps may be repeated
  std::optional<SimulationState> start_state_;  ///< before the last request's steps
  std::uint64_t last_step_ = 0;
  bool warned_chattering_ = false;
  std::vector<Eigen::Vector2d> forces_;
  std::vector<double> torques_;
};

}  // namespace

void register_serve_command(CLI::App& app, int& exit_code) {
  auto* serve = app.add_subcommand("serve", "serve the coupler on ENDPOINT (ipc://path or tcp://host:port)");
  struct Options {
    std::string endpoint;
    long parent_pid = 0;
    double idle_timeout = 600.0;
    wire::ServeOptions wire;  // size limit and CURVE key files (solver_server.hpp)
  };
  auto options = std::make_shared<Options>();
  serve->add_option("endpoint", options->endpoint, "ZeroMQ endpoint to bind")->required();
  serve->add_option("--parent-pid", options->parent_pid, "exit when this process (the coupler) is gone");
  serve->add_option("--idle-timeout", options->idle_timeout, "seconds to wait for the coupler's next message")
      ->check(CLI::PositiveNumber);
  serve->add_option("--max-message-bytes", options->wire.max_message_bytes, "largest message accepted, bytes")
      ->check(CLI::Range(4096L, 2147483647L));
  serve->add_option("--curve-secret", options->wire.curve_secret, "this solver's CURVE key (NAME.key_secret)");
  serve->add_option("--curve-allow", options->wire.curve_allow, "a coupler's public key (NAME.key) or a folder of them");
  serve->callback([options, &exit_code] {
    // Warnings (a chattering contact) go to stderr as `[dem] [warning] ...`, as in `dem run`; stdout stays unused.
    output::setup_logging("dem", spdlog::level::info);
    DemServer server;
    wire::ServeOptions serve_options = options->wire;
    serve_options.parent_pid = options->parent_pid;
    serve_options.idle_timeout = std::chrono::milliseconds(static_cast<long>(options->idle_timeout * 1000));
    exit_code = wire::serve(options->endpoint, server, serve_options);
  });
}

}  // namespace cosim::dem::app
