// `fluid run`: the scenario's box, gravity, tapping, time and fluid sections, and its `holes:` moving rigidly with
// their constant velocities, through PoreFlow; frames and per-hole forces into the HDF5 run file.
//
//   fluid run scenarios/fluid-holes.yaml --out holes.h5 --json
//
// 1. Load and validate the scenario (nothing is written when it is wrong).
// 2. Mesh the pore space with the holes at t = 0 (a hole outside the box or overlapping another is bad input).
// 3. Create the run file; then for each step n: poses at t_{n+1} = (n+1)·dt, wall velocities of the tapping
//    pulse, PoreFlow::advance; a frame every output.interval (and every step inside output.window).
//
// Holes are the fluid's boundaries as given (fluid.core_ratio scales particles in coupled runs, not holes).
// Hole i at time t: position_i + velocity_i·t, angle_i + angular_velocity_i·t; its body frame is that of its
// vertices (not shifted to the centroid). In the run file, /frames hold the holes (centroid, angle, velocities)
// with zero mass; /series/com is the mean hole centroid and the energies are zero (the holes are prescribed).
#include "run_command.hpp"
#include "core_placement.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cosim/fluid/pore_flow.hpp"
#include "cosim/fluid/pore_flow_scenario.hpp"
#include "cosim/output/logging.hpp"
#include "cosim/output/output_window.hpp"
#include "cosim/output/progress.hpp"
#include "cosim/output/run_file.hpp"
#include "cosim/output/stop_signals.hpp"
#include "cosim/output/run_paths.hpp"
#include "cosim/output/summary.hpp"
#include "cosim/scenario/files_read.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/scenario/tapping_pulse.hpp"

namespace cosim::fluid::app {
namespace {

constexpr int kExitSolverFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitOutputFailed = 3;  // as `dem run`: the run file could not be written (a full disk); it keeps its frames
constexpr int kExitBlowUp = 4;  // as `dem run`: the flow blew up (NavierStokesSolver's FlowBlowUp)

struct RunArguments {
  std::string scenario_file;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
  bool json = false;
  std::string log_level = "info";
};

/// A user-facing input problem: printed as "fluid: <file>: <message>", exit code 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

WallVelocities wall_velocities(const std::optional<scenario::Tapping>& tapping, double t) {
  WallVelocities v;
  if (!tapping) return v;
  const Eigen::Vector2d up(0, scenario::pulse_velocity(*tapping, t));
  v.floor = up;
  if (tapping->walls == scenario::TappingWalls::all) v.left = v.right = v.lid = up;
  return v;
}

PoreFlowConfig config_from(const scenario::Scenario& s) {
  PoreFlowConfig c = pore_flow_config(s);
  for (const auto& hole : s.holes) c.cores.push_back(hole.vertices);
  return c;
}

std::vector<RigidPose> poses_at(const scenario::Scenario& s, double t) {
  std::vector<RigidPose> poses;
  for (const auto& h : s.holes) poses.push_back({h.position + t * h.velocity, h.angle + t * h.angular_velocity});
  return poses;
}

output::ParticleShapes hole_shapes(const scenario::Scenario& s) {
  output::ParticleShapes shapes;
  shapes.offsets.push_back(0);
  for (const auto& h : s.holes) {
    const Eigen::Vector2d c = geometry::centroid(h.vertices);
    for (const auto& v : h.vertices) shapes.vertices.push_back(v - c);
    shapes.offsets.push_back(static_cast<std::int64_t>(shapes.vertices.size()));
    shapes.mass.push_back(0.0);
    shapes.inertia.push_back(0.0);
  }
  return shapes;
}

std::int64_t write_mesh(output::RunFile& file, const TaylorHoodSpace& space) {
  std::vector<std::int64_t> triangles;
  triangles.reserve(static_cast<std::size_t>(6 * space.triangle_count()));
  for (int t = 0; t < space.triangle_count(); ++t)
    for (int node : space.element_nodes(t)) triangles.push_back(node);
  return file.write_fluid_mesh({.nodes = space.p2_nodes(), .triangles = triangles, .nodes_per_triangle = 6,
                                .vertex_count = space.vertex_count()});
}

/// The holes' frame and the fluid's, appended together.
void write_frame(output::RunFile& file, const scenario::Scenario& s, const PoreFlow& flow, std::int64_t mesh_version,
                 const std::vector<SurfaceForces>& forces, double t, std::int64_t step) {
  const std::size_t n = s.holes.size();
  std::vector<Eigen::Vector2d> position(n), velocity(n), force(n), force_pressure(n), force_viscous(n);
  std::vector<double> angle(n), angular_velocity(n), torque(n), torque_pressure(n), torque_viscous(n);
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& h = s.holes[i];
    const RigidPose& pose = flow.poses()[i];
    position[i] = flow.core_centroid(static_cast<int>(i));
    const Eigen::Vector2d r = position[i] - pose.position;
    velocity[i] = h.velocity + h.angular_velocity * Eigen::Vector2d(-r.y(), r.x());
    angle[i] = pose.angle;
    angular_velocity[i] = h.angular_velocity;
    com += position[i] / static_cast<double>(n);
    if (i < forces.size()) {
      force_pressure[i] = forces[i].pressure;
      force_viscous[i] = forces[i].viscous;
      force[i] = forces[i].applied_force();
      torque[i] = forces[i].applied_torque();
      torque_pressure[i] = forces[i].torque_pressure;
      torque_viscous[i] = forces[i].torque_viscous;
    } else {  // the initial frame, before any step
      force_pressure[i] = force_viscous[i] = force[i] = Eigen::Vector2d::Zero();
      torque[i] = torque_pressure[i] = torque_viscous[i] = 0;
    }
  }
  const FlowState state = flow.state();
  file.append_fluid_frame({.mesh_version = mesh_version, .nodes = flow.space().p2_nodes(), .velocity = state.velocity,
                           .pressure = state.pressure, .force = force, .force_pressure = force_pressure,
                           .force_viscous = force_viscous, .torque = torque, .torque_pressure = torque_pressure,
                           .torque_viscous = torque_viscous});
  file.append_series({.time = t, .step = step, .com = com, .kinetic_energy = 0, .potential_energy = 0});
  file.append_frame({.time = t, .step = step, .position = position, .angle = angle, .velocity = velocity,
                     .angular_velocity = angular_velocity});
}

/// Closes the run file (the XDMF sidecar is rewritten) where a forced stop cannot cut it short.
// Closes the run file; a failure to write its last part (a full disk) is reported, and the file keeps every frame
// committed before it. Returns false then.
bool close_run_file(output::RunFile& file, output::StopSignals& signals) {
  const auto writing = signals.output_write();
  try {
    file.close();
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "fluid: %s\n", e.what());
    return false;
  }
  return true;
}

int run(const RunArguments& args) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  // First, so the fluid's worker threads inherit the blocked mask: SIGINT/SIGTERM are asked after every step;
  // the phases before the time loop, which cannot ask (meshing), are ended after output::kStopGrace.
  output::StopSignals signals(output::kStopGrace);
  if (!output::setup_logging_or_report("fluid", args.log_level)) return kExitBadInput;

  // 1. The scenario.
  scenario::Scenario s;
  try {
    s = scenario::load_scenario(args.scenario_file, args.overrides);
    if (!s.fluid) throw BadInput(args.scenario_file + ": fluid: `fluid run` needs a fluid section");
    if (!s.time.dt) throw BadInput(args.scenario_file + ": time.dt: `fluid run` needs a fixed time step");
    if ((s.box.lid || s.fluid->top == scenario::FluidTop::wall) && s.tapping && s.tapping->amplitude > 0 &&
        s.tapping->walls == scenario::TappingWalls::bottom && s.fluid->wall_velocity == scenario::FluidWallVelocity::full)
      throw BadInput(args.scenario_file +
                     ": tapping.walls: with fluid.wall_velocity full, tapping only the floor of a closed box pushes fluid "
                     "into it; use `all`, an open top or fluid.wall_velocity tangential");
    if (s.holes.empty()) spdlog::warn("{}: holes: none given; the fluid fills the whole box", args.scenario_file);
    // The run file may be none of the run's inputs, nor its own sidecar (found before the meshing's minutes).
    output::check_run_paths(output::program_run_paths(args.out.empty() ? s.output.file : std::filesystem::path(args.out),
                                                      !args.out.empty(), s.output.xdmf, {}, {}, scenario::files_read(s)),
                            args.force ? output::OverwritePolicy::kOverwrite : output::OverwritePolicy::kRefuse);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fluid: %s\n", e.what());
    return kExitBadInput;
  }
  const double dt = *s.time.dt;
  const auto steps = static_cast<std::int64_t>(std::ceil(s.time.end / dt - 1e-9));

  // 2. The pore space at t = 0.
  std::unique_ptr<PoreFlow> flow;
  const auto mesh_start = Clock::now();
  try {
    const PoreFlowConfig config = config_from(s);
    if (const auto problem = core_placement_problem(config.cores, poses_at(s, 0), config.width, config.height, "hole"))
      throw std::invalid_argument(*problem + " at t = 0");
    flow = std::make_unique<PoreFlow>(config, poses_at(s, 0));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fluid: %s: holes: %s\n", args.scenario_file.c_str(), e.what());
    return kExitBadInput;
  }
  const double initial_mesh_seconds = std::chrono::duration<double>(Clock::now() - mesh_start).count();
  const MeshQuality q0 = flow->mesh_quality();
  spdlog::info("pore space: {} holes, {} triangles, {} DOFs, min angle {:.1f}°, max aspect {:.2f}", s.holes.size(),
               q0.triangle_count, flow->space().dof_count(), q0.min_angle_deg, q0.max_aspect_ratio);

  // 3. The run file, then the time loop (every step asks for a signal from here on).
  signals.time_loop_begins();
  const std::filesystem::path out = args.out.empty() ? s.output.file : std::filesystem::path(args.out);
  std::optional<output::RunFile> file;
  try {
    const auto writing = signals.output_write();
    file.emplace(output::RunFile::create(
        out, "fluid", s.resolved_yaml,
        {.overwrite = args.force ? output::OverwritePolicy::kOverwrite : output::OverwritePolicy::kRefuse,
         .xdmf = s.output.xdmf}));
    file->write_particles(hole_shapes(s));
    file->enable_fluid(s.holes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fluid: %s\n", e.what());
    return kExitBadInput;
  }
  std::int64_t mesh_version = 0;
  int written_version = flow->mesh_version();
  {
    const auto writing = signals.output_write();
    mesh_version = write_mesh(*file, flow->space());
    write_frame(*file, s, *flow, mesh_version, {}, 0.0, 0);
  }

  PoreFlowSeconds seconds;
  double output_seconds = 0;
  std::int64_t newton_iterations = 0;
  const double interval = output::interval_on_the_step_grid(s.output.interval, dt);
  double next_output = interval;
  output::ProgressReporter progress(s.time.end);
  std::int64_t n = 0;
  int stopped_by = 0;
  try {
    for (n = 1; n <= steps; ++n) {
      const double t = static_cast<double>(n) * dt;
      const std::vector<RigidPose> poses = poses_at(s, t);
      // Holes that reach a wall or each other cannot be meshed at any dt: say so rather than "reduce dt".
      if (const auto problem = core_placement_problem(flow->config().cores, poses, s.box.width, s.box.height, "hole"))
        throw std::invalid_argument(args.scenario_file + ": holes: their motion leaves no pore space to mesh: " +
                                    *problem);
      std::vector<Eigen::Vector2d> v;
      std::vector<double> w;
      for (const auto& h : s.holes) {
        v.push_back(h.velocity);
        w.push_back(h.angular_velocity);
      }
      const PoreFlowStep step = flow->advance(dt, poses, v, w, wall_velocities(s.tapping, t));
      if (!step.converged) spdlog::warn("step {}: Newton did not reach the tolerance in {} iterations", n, step.newton_iterations);
      if (step.remesh_reason != RemeshReason::None)
        spdlog::debug("step {}: re-meshed ({}), {} triangles", n, to_string(step.remesh_reason),
                      flow->space().triangle_count());
      newton_iterations += step.newton_iterations;
      seconds.mesh_motion += step.seconds.mesh_motion;
      seconds.remesh += step.seconds.remesh;
      seconds.assemble += step.seconds.assemble;
      seconds.factor += step.seconds.factor;
      seconds.solve += step.seconds.solve;

      // A signal stops the run after this step, which is then written as the last frame.
      if (const std::optional<int> signal = signals.pending()) stopped_by = *signal;
      const bool in_window = s.output.window && output::in_output_window(t, s.output.window->start, s.output.window->end,
                                                                         s.output.window->period, 1e-12);
      if (t >= next_output - 1e-9 * dt || in_window || n == steps || stopped_by != 0) {
        const auto phase = Clock::now();
        const auto writing = signals.output_write();
        if (flow->mesh_version() != written_version) {
          mesh_version = write_mesh(*file, flow->space());
          written_version = flow->mesh_version();
        }
        write_frame(*file, s, *flow, mesh_version, step.forces, t, n);
        while (next_output <= t + 1e-9 * dt) next_output += interval;
        output_seconds += std::chrono::duration<double>(Clock::now() - phase).count();
      }
      progress.update(t, n);
      if (stopped_by != 0) break;
    }
  } catch (const FlowBlowUp& e) {
    std::fprintf(stderr, "fluid: step %lld (t = %.6g s): %s\nfluid: the frames written before step %lld are kept in %s\n",
                 static_cast<long long>(n), static_cast<double>(n) * dt, e.what(), static_cast<long long>(n),
                 out.string().c_str());
    close_run_file(*file, signals);
    return kExitBlowUp;
  } catch (const std::exception& e) {
    // The run file keeps every finished frame.
    std::fprintf(stderr, "fluid: step %lld (t = %.6g s): %s\n", static_cast<long long>(n),
                 static_cast<double>(n) * dt, e.what());
    close_run_file(*file, signals);
    if (dynamic_cast<const output::OutputError*>(&e) != nullptr) return kExitOutputFailed;
    return dynamic_cast<const std::invalid_argument*>(&e) != nullptr ? kExitBadInput : kExitSolverFailed;
  }
  if (stopped_by != 0) {
    progress.finish(static_cast<double>(n) * dt, n);
    if (!close_run_file(*file, signals)) return kExitOutputFailed;
    std::fprintf(stderr, "fluid: stopped by signal %d at step %lld (t = %.6g s); %s ends with its frame\n", stopped_by,
                 static_cast<long long>(n), static_cast<double>(n) * dt, out.string().c_str());
    return output::exit_code_for_signal(stopped_by);
  }
  progress.finish(static_cast<double>(steps) * dt, steps);
  if (!close_run_file(*file, signals)) return kExitOutputFailed;

  output::RunSummary summary;
  summary.program = "fluid";
  summary.steps = steps;
  summary.simulated_time = static_cast<double>(steps) * dt;
  summary.wall_time = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.particles = static_cast<std::int64_t>(s.holes.size());
  summary.output_path = out.string();
  summary.extra = {{"remeshes", flow->remesh_count()},
                   {"newton_iterations", newton_iterations},
                   {"dofs", flow->space().dof_count()},
                   {"triangles", flow->space().triangle_count()},
                   {"seconds",
                    {{"initial_mesh", initial_mesh_seconds},  // CGAL mesh, mesh motion and solver set-up
                     {"mesh_motion", seconds.mesh_motion},
                     {"remesh", seconds.remesh},
                     {"assemble", seconds.assemble},
                     {"factor", seconds.factor},
                     {"solve", seconds.solve},
                     {"output", output_seconds},
                     {"total", summary.wall_time}}}};
  if (args.json) std::printf("%s\n", output::summary_json_line(summary).c_str());
  else std::printf("%s\n", output::summary_paragraph(summary).c_str());
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand("run", "fluid-only run: rigid holes moving at constant velocities (ALE)");
  cmd->add_option("scenario", args->scenario_file, "scenario file (YAML) with fluid and holes sections")->required();
  cmd->add_option("--out", args->out, "output HDF5 file (default: output.file of the scenario)");
  cmd->add_option("--set", args->overrides, "override a scenario value: key.path=value (repeatable)");
  cmd->add_flag("--force", args->force, "replace an existing output file");
  cmd->add_flag("--json", args->json, "print a one-line JSON summary on stdout");
  cmd->add_option("--log-level", args->log_level, "trace, debug, info, warn, error, critical, off");
  cmd->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace cosim::fluid::app
