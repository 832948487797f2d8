// The drag-law fluid: an unresolved fluid that speaks the same protocol as the FEM fluid, so the coupler can be
// run (and tested) with a cheap approximate model. Per particle, from the state at the requested time:
//   viscous part  F_v = -c v,               torque 0         (linear drag, c = coupling.drag_coefficient)
//   pressure part F_p = -rho_f g A_core,    torque 0         (buoyancy of the core, Archimedes)
// c in N·s/m² per m depth, rho_f = fluid.density, A_core the area of the core outline the coupler sends.
// Buoyancy is applied when the scenario has a fluid section (it must: without one the run is dry and the
// coupler starts no fluid).
#pragma once

#include "cosim/wire/solver_server.hpp"

#include <Eigen/Core>

#include <vector>

namespace cosim::coupler {

/// Pure drag-law loads for the given states (see the file comment).
std::vector<wire::FluidLoad> drag_law_loads(const std::vector<wire::ParticleState>& states, double drag_coefficient,
                                            const std::vector<double>& core_areas, double fluid_density,
                                            const Eigen::Vector2d& gravity);

class DragLawFluid final : public wire::SolverBackend {
 public:
  Started start(const wire::Hello& hello) override;
  wire::Ready accept_setup(const wire::Setup& setup) override;
  wire::StepReply step(const wire::StepRequest& request) override;
  /// Stateless between steps (the loads depend on the request only): a checkpoint writes nothing, a restore
  /// reads nothing; both only acknowledge.
  wire::CheckpointDone checkpoint(const wire::CheckpointRequest& request) override;

 private:
  double time_ = 0.0;               // s, the end of the last step (for CheckpointDone)
  double drag_coefficient_ = 0.0;   // N·s/m² (per m depth)
  double fluid_density_ = 0.0;      // kg/m³
  Eigen::Vector2d gravity_ = Eigen::Vector2d::Zero();  // m/s²
  std::vector<double> core_areas_;  // m², in Setup order
  std::vector<std::uint32_t> ids_;
};

}  // namespace cosim::coupler
