// The fluid's side of the coupling: cosim.proto requests -> PoreFlow (pore_flow.hpp).
//   Hello        -> read the scenario's fluid section (PoreFlowConfig)
//   Setup        -> mesh the pore space around the cores at their initial poses
//   StepRequest  -> PoreFlow::advance to the poses and velocities of the request (with `repeat`, implicit
//                   coupling, first restore the snapshot taken before the last step); reply the per-core loads:
//                   the variationally consistent (residual) force and torque, which the DEM is given, and the
//                   boundary integrals' pressure part eq. (6) and viscous part eqs. (7)-(8); torques about the
//                   core centroid (the particle's centre of mass: the core is the outline scaled about it); and
//                   the flow's energy integrals (flow_energy.hpp)
//   FrameRequest -> mesh vertices, triangles, velocity and pressure at the vertices
//   CheckpointRequest -> write PoreFlow::snapshot() into the group /fluid of the coupled checkpoint file
//                   (fluid::write_state), or restore it from there (after the Setup of a restart)
#include "serve.hpp"
#include "core_placement.hpp"

#include "cosim/fluid/flow_energy.hpp"
#include "cosim/fluid/pore_flow.hpp"
#include "cosim/geometry/polygon.hpp"
#include "cosim/fluid/pore_flow_scenario.hpp"
#include "cosim/fluid/pore_flow_state.hpp"
#include "cosim/fluid/threads.hpp"
#include "cosim/output/checkpoint_file.hpp"
#include "cosim/output/foreign_file_guard.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/version.hpp"
#include "cosim/wire/solver_server.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

namespace cosim::fluid::app {
namespace {

WallVelocities walls_from(const std::vector<wire::WallVelocity>& walls) {
  WallVelocities w;
  for (const auto& v : walls) {
    switch (v.wall) {
      case wire::Wall::bottom: w.floor = v.velocity; break;
      case wire::Wall::left: w.left = v.velocity; break;
      case wire::Wall::right: w.right = v.velocity; break;
      case wire::Wall::top: w.lid = v.velocity; break;
    }
  }
  return w;
}

// Limits on a Setup, checked before CGAL meshes it (docs/reliability.md, "Resource limits"): a hostile or broken peer
// (a core of 10^6 vertices, a 1e-6 m mesh size) must get an error reply, not minutes of meshing and gigabytes.
constexpr double kMaxTriangles = 2.0e6;                // ~ 8e6 P2 velocity nodes: several GB with the factorization

// At least this many triangles: the pore area over the area of an equilateral triangle of edge fluid.mesh_size
// (PoreMeshOptions::max_size bounds every edge of a Graded or Uniform mesh from above; the mesher refines near the
// cores and in throats, never coarsens, so the real count is higher). A Paper mesh has no size bound: 0.
double fewest_triangles(const PoreFlowConfig& c) {
  if (c.mesh.kind == PoreMeshKind::Paper) return 0.0;
  double pore = c.width * c.height;
  for (const auto& core : c.cores) pore -= geometry::area(core);
  return std::max(pore, 0.0) / (std::sqrt(3.0) / 4.0 * c.mesh.max_size * c.mesh.max_size);
}

void check_setup_cost(const PoreFlowConfig& c) {
  for (std::size_t i = 0; i < c.cores.size(); ++i) {
    if (c.cores[i].size() > static_cast<std::size_t>(scenario::kMaxCorners))
      throw wire::InvalidRequest("Setup: core " + std::to_string(i) + " has " + std::to_string(c.cores[i].size()) +
                                 " vertices, more than the " + std::to_string(scenario::kMaxCorners) +
                                 " a polygon may have (scenario::kMaxCorners)");
  }
  const double triangles = fewest_triangles(c);
  if (!(triangles <= kMaxTriangles)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "Setup: meshing the %.3g m x %.3g m pore space at fluid.mesh_size = %.3g m takes at least %.3g "
                  "triangles, more than the %.3g this fluid meshes (raise fluid.mesh_size)",
                  c.width, c.height, c.mesh.max_size, triangles, kMaxTriangles);
    throw wire::InvalidRequest(text);
  }
}

class PoreFlowServer final : public wire::SolverBackend {
 public:
  Started start(const wire::Hello& hello) override {
    const auto s = scenario::parse_scenario(hello.scenario_yaml, hello.scenario_name);
    if (!s.fluid) throw std::runtime_error(hello.scenario_name + ": no fluid section: nothing for the fluid to do");
    config_ = pore_flow_config(s);
    end_time_ = s.time.end;
    keep_start_state_ = s.coupling.scheme == scenario::CouplingScheme::implicit_iterated;
    wire::Handshake h;
    h.solver_name = "cosim-fluid";
    h.solver_version = cosim::version_line();
    h.kind = wire::SolverKind::fluid;
    h.capabilities.provides_forces = true;
    h.capabilities.supports_subcycling = true;
    h.capabilities.provides_fluid_fields = true;
    h.threads = static_cast<std::uint32_t>(fluid::thread_count());
    return {h, std::nullopt};
  }

  wire::Ready accept_setup(const wire::Setup& setup) override {
    if (flow_) throw wire::InvalidRequest("a second Setup: the pore space is already meshed");
    if (!setup.outlines_are_cores) throw wire::InvalidRequest("Setup: expected particle cores, got full outlines");
    config_.cores.clear();
    for (const auto& p : setup.particles) config_.cores.push_back(p.outline);
    check_setup_cost(config_);
    if (const auto problem = core_placement_problem(config_.cores, poses_of(setup.initial), config_.width, config_.height))
      throw wire::InvalidRequest("Setup: the cores leave no pore space to mesh: " + *problem);
    flow_ = std::make_unique<PoreFlow>(config_, poses_of(setup.initial));
    remeshes_ = flow_->remesh_count();
    return {static_cast<std::uint64_t>(flow_->space().vertex_count()),
            static_cast<std::uint64_t>(flow_->space().triangle_count())};
  }

  wire::StepReply step(const wire::StepRequest& request) override {
    if (!flow_) throw wire::InvalidRequest("StepRequest before Setup");
    const auto n = static_cast<std::size_t>(flow_->core_count());
    if (request.states.size() != n)
      throw wire::InvalidRequest("StepRequest has " + std::to_string(request.states.size()) + " particle states for " +
                               std::to_string(n) + " cores");
    std::vector<Eigen::Vector2d> velocities(n);
    std::vector<double> angular(n);
    for (std::size_t i = 0; i < n; ++i) {
      velocities[i] = request.states[i].velocity;
      angular[i] = request.states[i].angular_velocity;
    }
    // One fluid step of dt per request: `substeps` is the DEM's (its k steps between two fluid solves). A larger
    // value would also advance the step numbering by it (solver_server.cpp), so it is refused, not ignored.
    // A fluid step longer than the whole run (dt = 1e300 s) is a broken peer's, not a step to attempt.
    if (!(request.dt <= end_time_))
      throw wire::InvalidRequest("StepRequest dt = " + std::to_string(request.dt) + " s is longer than the run (time.end = " +
                                 std::to_string(end_time_) + " s)");
    if (request.substeps != 1)
      throw wire::InvalidRequest("StepRequest of " + std::to_string(request.substeps) +
                                 " substeps: the fluid takes one step of dt per request (substeps 1)");
    // Cores that overlap or leave the box cannot be meshed at any dt: say so (before anything changes) rather
    // than "a fresh mesh inverts; reduce dt".
    const auto poses = poses_of(request.states);
    if (const auto problem = core_placement_problem(config_.cores, poses, config_.width, config_.height))
      throw wire::InvalidRequest("StepRequest for step " + std::to_string(request.step) + " (t = " +
                                 std::to_string(request.time + request.dt) + " s): the cores leave no pore space to mesh: " +
                                 *problem);
    // The implicit scheme's snapshot/restore is the fluid's work (the restore re-factors the mesh extension):
    // reported in `compute`, not left to the coupler's `messaging`.
    const auto keep_start = std::chrono::steady_clock::now();
    if (request.repeat) {
      if (!start_state_ || request.step != last_step_)
        throw wire::InvalidRequest("StepRequest repeats step " + std::to_string(request.step) +
                                   (start_state_ ? ", the last step was " + std::to_string(last_step_)
                                                 : ", but no step is kept to repeat (coupling.scheme is not implicit)"));
      flow_->restore(*start_state_);
      remeshes_ = flow_->remesh_count();
    } else if (keep_start_state_) {
      start_state_ = flow_->snapshot();
    }
    last_step_ = request.step;
    const double keep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - keep_start).count();
    const auto result = flow_->advance(request.dt, poses, velocities, angular, walls_from(request.walls));
    if (!result.converged)
      throw std::runtime_error("the Navier-Stokes step did not converge in " +
                               std::to_string(result.newton_iterations) + " Newton iterations (dt = " +
                               std::to_string(request.dt) + " s)");
    wire::StepReply reply;
    reply.step = request.step;
    reply.time = request.time + request.dt;
    reply.loads.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& f = result.forces[i];
      reply.loads[i].pressure = {f.pressure, f.torque_pressure};  // eq. (6)
      reply.loads[i].viscous = {f.viscous, f.torque_viscous};     // eqs. (7)-(8)
      reply.loads[i].reaction = wire::Load{f.applied_force(), f.applied_torque()};  // the residual load (after a step)
    }
    const auto energy_start = std::chrono::steady_clock::now();
    const FlowEnergy energy =
        flow_energy(flow_->space(), flow_->state().velocity, config_.density, config_.viscosity, config_.gravity);
    reply.fluid_energy = wire::FluidEnergy{energy.kinetic, energy.dissipation_rate, energy.gravity_power};
    const double energy_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - energy_start).count();
    reply.seconds.mesh = result.seconds.mesh_motion + result.seconds.remesh;
    reply.seconds.compute = std::max(0.0, result.seconds.total - reply.seconds.mesh) + keep_seconds + energy_seconds;
    reply.seconds.assemble = result.seconds.assemble;
    reply.seconds.factor = result.seconds.factor;
    reply.seconds.solve = result.seconds.solve;
    reply.factorizations = static_cast<std::uint32_t>(result.factorizations);
    reply.krylov_iterations = static_cast<std::uint32_t>(result.krylov_iterations);
    reply.remeshes = static_cast<std::uint32_t>(result.remesh_count - remeshes_);
    remeshes_ = result.remesh_count;
    return reply;
  }

  wire::CheckpointDone checkpoint(const wire::CheckpointRequest& request) override {
    if (!flow_) throw wire::InvalidRequest("CheckpointRequest before Setup");
    if (!request.restore) {
      output::H5File file = output::open_checkpoint_for_writing(request.path);
      write_state(file, "/fluid", flow_->snapshot());
      file.close();
      return {request.path, flow_->time()};
    }
    try {
      const auto read = [&] { return read_state(output::open_checkpoint(request.path), "/fluid"); };
      output::read_in_child_first(request.path, [&] { (void)read(); });  // a libhdf5 crash: an error naming the file
      flow_->restore(read());  // refused: nothing changes
    } catch (const std::exception& e) {  // OutputError (file), std::invalid_argument (not this pore space)
      throw wire::InvalidRequest(e.what());
    }
    remeshes_ = flow_->remesh_count();
    start_state_.reset();  // a restart continues between two steps: there is nothing to repeat
    return {request.path, flow_->time()};
  }

  wire::FluidFrame frame(const wire::FrameRequest& request) override {
    if (!flow_) throw wire::InvalidRequest("FrameRequest before Setup");
    const auto& space = flow_->space();
    const auto state = flow_->state();
    const int vertices = space.vertex_count();
    wire::FluidFrame f;
    f.step = request.step;
    f.time = flow_->time();
    // P2 nodes start with the mesh vertices, at their current (moved) positions.
    f.nodes.assign(space.p2_nodes().begin(), space.p2_nodes().begin() + vertices);
    f.velocity.assign(state.velocity.begin(), state.velocity.begin() + vertices);
    f.pressure.assign(state.pressure.begin(), state.pressure.begin() + vertices);
    for (const auto& t : space.mesh().triangles)
      f.triangles.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                             static_cast<std::uint32_t>(t[2])});
    return f;
  }

 private:
  static std::vector<RigidPose> poses_of(const std::vector<wire::ParticleState>& states) {
    std::vector<RigidPose> poses;
    for (const auto& s : states) poses.push_back({s.position, s.angle});
    return poses;
  }

  PoreFlowConfig config_;
  std::unique_ptr<PoreFlow> flow_;
  double end_time_ = 0.0;                       ///< s, the scenario's time.end: no step is longer
  bool keep_start_state_ = false;               ///< implicit coupling: steps may be repeated
  std::optional<PoreFlowState> start_state_;    ///< before the last step
  std::uint64_t last_step_ = 0;
  int remeshes_ = 0;
};

}  // namespace

void register_serve_command(CLI::App& app) {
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
  serve->callback([options] {
    PoreFlowServer server;
    wire::ServeOptions serve_options = options->wire;
    serve_options.parent_pid = options->parent_pid;
    serve_options.idle_timeout = std::chrono::milliseconds(static_cast<long>(options->idle_timeout * 1000));
    const int code = wire::serve(options->endpoint, server, serve_options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace cosim::fluid::app
