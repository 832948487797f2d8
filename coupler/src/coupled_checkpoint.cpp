// Coupled checkpoints (coupled_checkpoint.hpp): the coupler's group /coupler, the solvers' parts over the wire,
// and CoupledRun's side of a restart.
#include "cosim/coupler/coupled_checkpoint.hpp"

#include "cosim/output/checkpoint_file.hpp"
#include "cosim/output/checkpoint_group_reader.hpp"
#include "cosim/output/foreign_file_guard.hpp"
#include "cosim/output/output_window.hpp"

#include <cmath>

namespace cosim::coupler {
namespace {

constexpr std::string_view kProgram = "coupler run";
constexpr std::string_view kGroup = "/coupler";

std::string at(std::string_view name) { return std::string(kGroup) + "/" + std::string(name); }
/// The values of the datasets dem_energy (wire::DemEnergy's order) and fluid_energy (FluidEnergyLedger's).
constexpr std::size_t kDemEnergyValues = 12, kFluidEnergyValues = 6;

// Per particle: x, y, angle, vx, vy, omega (m, rad, m/s, rad/s).
std::vector<double> flat_states(const std::vector<wire::ParticleState>& states) {
  std::vector<double> out;
  for (const auto& s : states)
    out.insert(out.end(), {s.position.x(), s.position.y(), s.angle, s.velocity.x(), s.velocity.y(), s.angular_velocity});
  return out;
}

// Per particle: pressure fx, fy, torque, viscous fx, fy, torque (N/m, N·m/m).
std::vector<double> flat_fluid_loads(const std::vector<wire::FluidLoad>& loads) {
  std::vector<double> out;
  for (const auto& l : loads)
    out.insert(out.end(), {l.pressure.force.x(), l.pressure.force.y(), l.pressure.torque, l.viscous.force.x(),
                           l.viscous.force.y(), l.viscous.torque});
  return out;
}

// Per particle: the reaction's fx, fy, torque (N/m, N·m/m); empty when the fluid sends none (the drag law).
std::vector<double> flat_fluid_reactions(const std::vector<wire::FluidLoad>& loads) {
  std::vector<double> out;
  for (const auto& l : loads)
    if (l.reaction) out.insert(out.end(), {l.reaction->force.x(), l.reaction->force.y(), l.reaction->torque});
  return out;
}

// Per particle: fx, fy, torque.
std::vector<double> flat_loads(const std::vector<wire::Load>& loads) {
  std::vector<double> out;
  for (const auto& l : loads) out.insert(out.end(), {l.force.x(), l.force.y(), l.torque});
  return out;
}

void write_sample(output::H5File& file, std::string_view name, const std::optional<FluidSample>& sample) {
  if (!sample) return;
  const std::string group = at(name);
  file.create_group(group);
  file.set_attribute(group, "time", sample->time);
  file.write_dataset(group + "/loads", flat_loads(sample->loads), {sample->loads.size(), 3});
}

std::optional<FluidSample> read_sample(const output::H5File& file, std::string_view name) {
  const std::string group = at(name);
  if (!file.exists(group)) return std::nullopt;
  const output::CheckpointGroupReader r(file, group);
  FluidSample sample;
  sample.time = r.number("time");
  std::size_t rows = 0;
  const auto flat = r.double_rows("loads", 3, rows);
  for (std::size_t i = 0; i < rows; ++i) sample.loads.push_back({{flat[3 * i], flat[3 * i + 1]}, flat[3 * i + 2]});
  return sample;
}

void write_coupler_group(output::H5File& file, const CoupledRunState& s, const RunRecorder::Phase& phase,
                         const std::string& scenario_yaml) {
  const std::string g(kGroup);
  file.create_group(g);
  file.set_attribute(g, "step", s.step);
  file.set_attribute(g, "time", s.time);
  file.set_attribute(g, "fluid_step", s.fluid_step);
  file.set_attribute(g, "remeshes", s.remeshes);
  file.set_attribute(g, "dem_requests", s.dem_requests);
  file.set_attribute(g, "omega", s.omega);
  file.set_attribute(g, "implicit_steps", s.implicit_steps);
  file.set_attribute(g, "implicit_iterations", s.implicit_iterations);
  file.set_attribute(g, "implicit_max_per_step", s.implicit_max_per_step);
  file.set_attribute(g, "implicit_last_omega", s.implicit_last_omega);
  file.set_attribute(g, "particle_count", s.states.size());
  file.set_attribute(g, "output_next", phase.next_output);
  file.set_attribute(g, "output_last_written",
                     phase.last_written ? static_cast<std::int64_t>(*phase.last_written) : std::int64_t{-1});
  std::vector<std::int64_t> ids, wall_ids;
  for (const auto& p : s.states) ids.push_back(p.id);
  std::vector<double> wall_velocity;
  for (const auto& w : s.walls) {
    wall_ids.push_back(static_cast<std::int64_t>(w.wall));
    wall_velocity.insert(wall_velocity.end(), {w.velocity.x(), w.velocity.y()});
  }
  file.write_dataset(at("particle_ids"), ids, {ids.size()});
  file.write_dataset(at("states"), flat_states(s.states), {s.states.size(), 6});
  file.write_dataset(at("wall_ids"), wall_ids, {wall_ids.size()});
  file.write_dataset(at("wall_velocities"), wall_velocity, {wall_ids.size(), 2});
  file.write_dataset(at("fluid_loads"), flat_fluid_loads(s.fluid_loads), {s.fluid_loads.size(), 6});
  const std::vector<double> reactions = flat_fluid_reactions(s.fluid_loads);
  if (!reactions.empty()) file.write_dataset(at("fluid_reactions"), reactions, {reactions.size() / 3, 3});
  write_sample(file, "schedule_previous", s.schedule_previous);
  write_sample(file, "schedule_latest", s.schedule_latest);
  if (s.dem_energy) {
    const wire::DemEnergy& e = *s.dem_energy;
    file.write_dataset(at("dem_energy"),
                       std::vector<double>{e.kinetic_translational, e.kinetic_rotational, e.potential, e.elastic,
                                           e.tangential_spring, e.normal_damping, e.tangential_damping, e.sliding,
                                           e.wall_work, e.external_work, e.contact_model_work, e.residual},
                       {kDemEnergyValues});
  }
  if (s.fluid_energy) {
    const FluidEnergyLedger& f = *s.fluid_energy;
    file.write_dataset(at("fluid_energy"),
                       std::vector<double>{f.kinetic, f.dissipation, f.gravity_work, f.time,
                                           f.dissipation_rate, f.gravity_power},
                       {kFluidEnergyValues});
  }
  file.write_string_dataset("/scenario", scenario_yaml);
}

}  // namespace

CheckpointSchedule::CheckpointSchedule(double every, double start_time, double dt)
    : every_(every > 0.0 ? output::interval_on_the_step_grid(every, dt) : 0.0), half_step_(0.5 * dt), next_(every_) {
  if (every_ > 0.0) written(start_time);
}

void CheckpointSchedule::written(double time) {
  while (next_ <= time + half_step_) next_ += every_;
}

void write_coupled_checkpoint(const std::filesystem::path& path, CoupledRun& run, const RunRecorder& recorder,
                              const std::string& scenario_yaml) {
  const std::filesystem::path target = std::filesystem::absolute(path);
  const CoupledRunState state = run.state();
  const auto temporary = output::begin_checkpoint(target, kProgram, [&](output::H5File& file) {
    write_coupler_group(file, state, recorder.phase(), scenario_yaml);
  });
  try {
    run.checkpoint_solvers(temporary);
  } catch (...) {
    output::discard_checkpoint(temporary);  // the previous checkpoint stays whole; the half-written one goes
    throw;
  }
  output::commit_checkpoint(temporary, target);
}

namespace {

CouplerCheckpoint read_coupler_checkpoint_in_process(const std::filesystem::path& path) {
  const output::H5File file = output::open_checkpoint(path);
  const std::string program = output::checkpoint_program(file);
  if (program != kProgram)
    throw output::OutputError(path.string() + ": a checkpoint of \"" + program + "\", not of \"coupler run\"");
  const output::CheckpointGroupReader r(file, kGroup);
  CouplerCheckpoint c;
  CoupledRunState& s = c.run;
  s.step = static_cast<std::uint64_t>(r.count("step"));
  s.time = r.number("time");
  s.fluid_step = r.count("fluid_step");
  s.remeshes = r.count("remeshes");
  s.dem_requests = r.count("dem_requests");
  s.omega = r.number("omega");
  s.implicit_steps = r.count("implicit_steps");
  s.implicit_iterations = r.count("implicit_iterations");
  s.implicit_max_per_step = static_cast<int>(r.count("implicit_max_per_step"));
  s.implicit_last_omega = r.number("implicit_last_omega");
  const std::size_t n = r.count("particle_count");
  c.output.next_output = r.number("output_next");
  const std::int64_t last = r.integer("output_last_written");
  if (last >= 0) c.output.last_written = static_cast<std::uint64_t>(last);

  const auto ids = r.int64s("particle_ids", {n});
  const auto states = r.doubles("states", {n, 6});
  for (std::size_t i = 0; i < n; ++i) {
    const double* q = states.data() + 6 * i;
    if (ids[i] < 0 || ids[i] > std::int64_t{0xffffffff}) r.fail(r.path("particle_ids") + ": not a particle id");
    s.states.push_back({static_cast<std::uint32_t>(ids[i]), {q[0], q[1]}, q[2], {q[3], q[4]}, q[5]});
  }
  std::size_t walls = 0;
  const auto wall_ids = r.int64_rows("wall_ids", 0, walls);
  const auto wall_velocity = r.vectors("wall_velocities", walls);
  for (std::size_t w = 0; w < walls; ++w) {
    if (wall_ids[w] < 0 || wall_ids[w] > 3) r.fail(r.path("wall_ids") + ": " + std::to_string(wall_ids[w]) + " is not a wall");
    s.walls.push_back({static_cast<wire::Wall>(wall_ids[w]), wall_velocity[w]});
  }
  std::size_t loads = 0;
  const auto fluid = r.double_rows("fluid_loads", 6, loads);
  if (loads != 0 && loads != n) r.fail(r.path("fluid_loads") + " has " + std::to_string(loads) + " rows for " + std::to_string(n) + " particles");
  for (std::size_t i = 0; i < loads; ++i) {
    const double* q = fluid.data() + 6 * i;
    s.fluid_loads.push_back({{{q[0], q[1]}, q[2]}, {{q[3], q[4]}, q[5]}, std::nullopt});
  }
  if (file.exists(at("fluid_reactions"))) {
    std::size_t rows = 0;
    const auto reaction = r.double_rows("fluid_reactions", 3, rows);
    if (rows != loads) r.fail(r.path("fluid_reactions") + " has " + std::to_string(rows) + " rows for " + std::to_string(loads) + " fluid loads");
    for (std::size_t i = 0; i < rows; ++i)
      s.fluid_loads[i].reaction = wire::Load{{reaction[3 * i], reaction[3 * i + 1]}, reaction[3 * i + 2]};
  }
  s.schedule_previous = read_sample(file, "schedule_previous");
  s.schedule_latest = read_sample(file, "schedule_latest");
  // The energy terms; a checkpoint written without them continues with none (the columns then restart at 0).
  if (file.exists(r.path("dem_energy"))) {
    const std::vector<double> e = r.doubles("dem_energy", {kDemEnergyValues});
    s.dem_energy = wire::DemEnergy{e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], e[9], e[10], e[11]};
  }
  if (file.exists(r.path("fluid_energy"))) {
    const std::vector<double> f = r.doubles("fluid_energy", {kFluidEnergyValues});
    s.fluid_energy = FluidEnergyLedger{f[0], f[1], f[2], f[3], f[4], f[5]};
  }
  c.scenario_yaml = file.read_string_dataset("/scenario");
  return c;
}

}  // namespace

CouplerCheckpoint read_coupler_checkpoint(const std::filesystem::path& path) {
  // A user-supplied file: read first in a child, so that a libhdf5 crash on a damaged file is an error naming it.
  output::read_in_child_first(path, [&] { (void)read_coupler_checkpoint_in_process(path); });
  return read_coupler_checkpoint_in_process(path);
}

// ---- CoupledRun's side ---------------------------------------------------------------------------------------

CoupledRunState CoupledRun::state() const {
  CoupledRunState s;
  s.step = step_;
  s.time = time_;
  s.fluid_step = fluid_step_;
  s.remeshes = remeshes_;
  s.dem_requests = dem_requests_;
  s.omega = omega_;
  s.implicit_steps = counts_.steps;
  s.implicit_iterations = counts_.iterations;
  s.implicit_max_per_step = counts_.max_per_step;
  s.implicit_last_omega = counts_.last_omega;
  s.states = states_;
  s.walls = walls_;
  s.fluid_loads = fluid_loads_;
  s.schedule_previous = schedule_.previous();
  s.schedule_latest = schedule_.latest();
  s.dem_energy = dem_energy_;
  s.fluid_energy = fluid_energy_;
  return s;
}

void CoupledRun::checkpoint_solvers(const std::filesystem::path& checkpoint) {
  const wire::CheckpointRequest request{checkpoint.string(), false, 0};
  dem_.request<wire::CheckpointDone>(request);
  if (fluid_) fluid_->request<wire::CheckpointDone>(request);
}

void CoupledRun::resume(const std::filesystem::path& checkpoint, const CoupledRunState& s) {
  set_up();
  if (s.states.size() != dem_setup_.particles.size())
    throw SolverFailed(checkpoint.string() + ": the checkpoint has " + std::to_string(s.states.size()) +
                       " particles, the dem solver's Setup " + std::to_string(dem_setup_.particles.size()));
  if (fluid_ && (s.fluid_loads.size() != s.states.size() || !s.schedule_latest))
    throw SolverFailed(checkpoint.string() + ": the checkpoint has no fluid loads: not of a run with a fluid");
  const std::string path = std::filesystem::absolute(checkpoint).string();
  const auto dem_done = dem_.request<wire::CheckpointDone>(wire::CheckpointRequest{path, true, s.step});
  if (dem_done.time != s.time)
    throw SolverFailed("the dem solver restored t = " + std::to_string(dem_done.time) + " s from " + path +
                       ", the coupler's part is at t = " + std::to_string(s.time) + " s");
  if (fluid_) fluid_->request<wire::CheckpointDone>(wire::CheckpointRequest{path, true, s.fluid_step});
  step_ = s.step;
  time_ = s.time;
  fluid_step_ = s.fluid_step;
  remeshes_ = s.remeshes;
  dem_requests_ = s.dem_requests;
  omega_ = s.omega;
  counts_ = {s.implicit_steps, s.implicit_iterations, s.implicit_max_per_step, s.implicit_last_omega};
  states_ = s.states;
  walls_ = s.walls;
  fluid_loads_ = s.fluid_loads;
  schedule_.restore(s.schedule_previous, s.schedule_latest);
  dem_energy_ = s.dem_energy;
  fluid_energy_ = s.fluid_energy;
  observer_.on_setup(dem_setup_);
}

}  // namespace cosim::coupler
