#include "cosim/coupler/run_recorder.hpp"

#include "cosim/output/output_window.hpp"

#include <cmath>
#include <limits>

namespace cosim::coupler {

bool OutputSchedule::due(double time) const {
  if (window_ && output::in_output_window(time, window_->start, window_->end, window_->period, half_step_)) return true;
  return time >= next_ - half_step_;
}

void OutputSchedule::written(double time) {
  while (next_ <= time + half_step_) next_ += interval_;  // accumulated exactly as drive() does
}

RunRecorder::RunRecorder(output::RunFile& file, const scenario::Scenario& scenario, bool with_fluid, bool fluid_fields)
    : file_(file),
      gravity_(scenario.gravity),
      with_fluid_(with_fluid),
      fluid_fields_(fluid_fields),
      output_(scenario.output) {}

void RunRecorder::on_setup(const wire::Setup& dem_setup) {
  output::ParticleShapes shapes;
  shapes.offsets.push_back(0);
  for (const auto& p : dem_setup.particles) {
    shapes.vertices.insert(shapes.vertices.end(), p.outline.begin(), p.outline.end());
    shapes.offsets.push_back(static_cast<std::int64_t>(shapes.vertices.size()));
    shapes.mass.push_back(p.mass);
    shapes.inertia.push_back(p.inertia);
  }
  schedule_.emplace(output_, dem_setup.start_time, dem_setup.dt);
  mass_ = shapes.mass;
  inertia_ = shapes.inertia;
  file_.write_particles(shapes);
  file_.set_attribute("/particles", "dt", dem_setup.dt, "s");
  if (dem_setup.energy) energy_.emplace(file_, with_fluid_);
  if (!with_fluid_) return;
  const std::size_t n = dem_setup.particles.size();
  if (fluid_fields_) {
    file_.enable_fluid(n);
  } else {
    using output::ElementType;
    force_ = &file_.add_frame_dataset("/fluid/force", ElementType::kFloat64, {n, 2}, "N/m");
    force_pressure_ = &file_.add_frame_dataset("/fluid/force_pressure", ElementType::kFloat64, {n, 2}, "N/m");
    force_viscous_ = &file_.add_frame_dataset("/fluid/force_viscous", ElementType::kFloat64, {n, 2}, "N/m");
    torque_ = &file_.add_frame_dataset("/fluid/torque", ElementType::kFloat64, {n}, "N*m/m");
    torque_pressure_ = &file_.add_frame_dataset("/fluid/torque_pressure", ElementType::kFloat64, {n}, "N*m/m");
    torque_viscous_ = &file_.add_frame_dataset("/fluid/torque_viscous", ElementType::kFloat64, {n}, "N*m/m");
  }
}

bool RunRecorder::frame_due(std::uint64_t step, double time, bool last) const {
  if (last_written_ == step) return false;  // a stop reports the state of a step already written once more
  return last || schedule_->due(time);
}

void RunRecorder::on_state(const StepState& state, const wire::FluidFrame* fluid_frame) {
  if (!frame_due(state.step, state.time, state.last)) return;
  const auto& states = *state.states;
  const std::size_t n = states.size();
  std::vector<Eigen::Vector2d> position(n), velocity(n);
  std::vector<double> angle(n), angular_velocity(n);
  Eigen::Vector2d mass_moment = Eigen::Vector2d::Zero();
  double total_mass = 0.0, kinetic = 0.0, potential = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = states[i];
    position[i] = s.position;
    velocity[i] = s.velocity;
    angle[i] = s.angle;
    angular_velocity[i] = s.angular_velocity;
    mass_moment += mass_[i] * s.position;
    total_mass += mass_[i];
    kinetic += 0.5 * mass_[i] * s.velocity.squaredNorm() + 0.5 * inertia_[i] * s.angular_velocity * s.angular_velocity;
    potential -= mass_[i] * gravity_.dot(s.position);  // J/m, zero at the origin of the box frame
  }
  last_com_ = mass_moment / total_mass;
  const auto step = static_cast<std::int64_t>(state.step);
  if (energy_) write_energy(state);
  file_.append_series({state.time, step, *last_com_, kinetic, potential});
  if (with_fluid_) write_fluid(state, fluid_frame);
  file_.append_frame({state.time, step, position, angle, velocity, angular_velocity});
  schedule_->written(state.time);
  last_written_ = state.step;
}

void RunRecorder::write_energy(const StepState& state) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  output::ParticleEnergyRow p{nan, nan, nan, nan, nan, nan, nan, nan, nan, nan};
  output::FluidEnergyRow f{nan, 0.0, 0.0, 0.0};  // a fluid without energy integrals (none sent): its terms stay 0
  if (const wire::DemEnergy* e = state.dem_energy) {  // else a DEM that sent its budget in the Setup only: unknown
    p = {e->kinetic_translational, e->kinetic_rotational, e->elastic,   e->tangential_spring,
         e->normal_damping,        e->tangential_damping, e->sliding,   e->wall_work,
         e->contact_model_work,    e->residual};
    f.fluid_load_work = e->external_work;
  }
  if (!with_fluid_) return energy_->append(p);
  if (const FluidEnergyLedger* last_solve = state.fluid_energy) {
    const FluidEnergyLedger l = carried_to(*last_solve, state.time);
    f = {f.fluid_load_work, l.kinetic, l.dissipation, l.gravity_work};
  }
  energy_->append(p, f);
}

void RunRecorder::write_fluid(const StepState& state, const wire::FluidFrame* fluid_frame) {
  const auto& loads = *state.fluid_loads;
  const std::size_t n = loads.size();
  // force and torque: the load the particle was given; the boundary integrals' parts beside them.
  std::vector<Eigen::Vector2d> force(n), pressure(n), viscous(n);
  std::vector<double> torque(n), torque_pressure(n), torque_viscous(n);
  for (std::size_t i = 0; i < n; ++i) {
    pressure[i] = loads[i].pressure.force;
    viscous[i] = loads[i].viscous.force;
    force[i] = loads[i].total().force;
    torque[i] = loads[i].total().torque;
    torque_pressure[i] = loads[i].pressure.torque;
    torque_viscous[i] = loads[i].viscous.torque;
  }
  if (!fluid_fields_) {
    auto flat = [](const std::vector<Eigen::Vector2d>& v) {
      return std::span<const double>(v.empty() ? nullptr : v.front().data(), 2 * v.size());
    };
    force_->append(flat(force));
    force_pressure_->append(flat(pressure));
    force_viscous_->append(flat(viscous));
    torque_->append(torque);
    torque_pressure_->append(torque_pressure);
    torque_viscous_->append(torque_viscous);
    return;
  }
  if (!fluid_frame) throw std::logic_error("RunRecorder: a fluid frame is due but none was fetched");
  if (mesh_version_ < 0 || fluid_frame->triangles != mesh_triangles_) {
    std::vector<std::int64_t> triangles;
    for (const auto& t : fluid_frame->triangles) triangles.insert(triangles.end(), t.begin(), t.end());
    mesh_version_ = file_.write_fluid_mesh({fluid_frame->nodes, triangles, 3,
                                            static_cast<std::int64_t>(fluid_frame->nodes.size())});
    mesh_triangles_ = fluid_frame->triangles;
  }
  output::FluidFrame frame;
  frame.mesh_version = mesh_version_;
  frame.nodes = fluid_frame->nodes;
  frame.velocity = fluid_frame->velocity;
  frame.pressure = fluid_frame->pressure;
  frame.force = force;
  frame.force_pressure = pressure;
  frame.force_viscous = viscous;
  frame.torque = torque;
  frame.torque_pressure = torque_pressure;
  frame.torque_viscous = torque_viscous;
  file_.append_fluid_frame(frame);
}

}  // namespace cosim::coupler
