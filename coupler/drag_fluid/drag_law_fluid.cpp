#include "drag_law_fluid.hpp"

#include "cosim/geometry/polygon.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim/version.hpp"

#include <chrono>
#include <stdexcept>

namespace cosim::coupler {

std::vector<wire::FluidLoad> drag_law_loads(const std::vector<wire::ParticleState>& states, double drag_coefficient,
                                            const std::vector<double>& core_areas, double fluid_density,
                                            const Eigen::Vector2d& gravity) {
  std::vector<wire::FluidLoad> loads(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    loads[i].viscous.force = -drag_coefficient * states[i].velocity;        // F = -c v
    loads[i].pressure.force = -fluid_density * core_areas[i] * gravity;     // Archimedes: -rho_f A_core g
  }
  return loads;
}

wire::SolverBackend::Started DragLawFluid::start(const wire::Hello& hello) {
  const auto scenario = scenario::parse_scenario(hello.scenario_yaml, hello.scenario_name);
  if (!scenario.fluid) throw std::runtime_error(hello.scenario_name + ": the drag-law fluid needs a fluid section");
  drag_coefficient_ = scenario.coupling.drag_coefficient;
  fluid_density_ = scenario.fluid->density;
  gravity_ = scenario.gravity;
  wire::Handshake handshake;
  handshake.solver_name = "drag-law";
  handshake.solver_version = std::string(cosim::kVersion) + " (" + cosim::kGitRevision + ")";
  handshake.kind = wire::SolverKind::fluid;
  handshake.capabilities.provides_forces = true;
  handshake.threads = 1;
  handshake.capabilities.supports_subcycling = true;
  return {handshake, std::nullopt};
}

wire::Ready DragLawFluid::accept_setup(const wire::Setup& setup) {
  if (!setup.outlines_are_cores) throw std::runtime_error("Setup: expected particle cores, got full outlines");
  core_areas_.clear();
  ids_.clear();
  for (const auto& p : setup.particles) {
    core_areas_.push_back(geometry::area(p.outline));
    ids_.push_back(p.id);
  }
  return {};
}

wire::StepReply DragLawFluid::step(const wire::StepRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  if (request.states.size() != ids_.size())
    throw std::runtime_error("StepRequest has " + std::to_string(request.states.size()) + " particle states, Setup had " +
                             std::to_string(ids_.size()));
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (request.states[i].id != ids_[i])
      throw std::runtime_error("StepRequest: particle " + std::to_string(i) + " has id " +
                               std::to_string(request.states[i].id) + ", Setup had " + std::to_string(ids_[i]));
  wire::StepReply reply;
  reply.step = request.step;
  reply.time = request.time + request.dt;
  reply.loads = drag_law_loads(request.states, drag_coefficient_, core_areas_, fluid_density_, gravity_);
  // The energy integrals of this fluid (it has no kinetic energy of its own): the drag dissipates c·|v|², and
  // the fluid displaced by a moving core exchanges with it the buoyancy's power.
  wire::FluidEnergy energy;
  for (std::size_t i = 0; i < request.states.size(); ++i) {
    energy.dissipation_rate += drag_coefficient_ * request.states[i].velocity.squaredNorm();
    energy.gravity_power += reply.loads[i].pressure.force.dot(request.states[i].velocity);
  }
  reply.fluid_energy = energy;
  reply.seconds.compute = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  time_ = reply.time;
  return reply;
}

wire::CheckpointDone DragLawFluid::checkpoint(const wire::CheckpointRequest& request) {
  if (ids_.empty()) throw wire::InvalidRequest("CheckpointRequest before Setup");
  return {request.path, time_};
}

}  // namespace cosim::coupler
