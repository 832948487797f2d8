// The energy integrals of a P2 velocity field, per 1 m depth: the kinetic energy, the viscous dissipation rate
// of the true-stress form and the power of gravity (docs/output.md "The energy budget"). A coupled run
// accumulates the two rates over the fluid steps into its budget.
#pragma once

#include <span>

#include <Eigen/Core>

#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

struct FlowEnergy {
  double kinetic = 0;           ///< ∫ ½ρ|u|² dx, J/m
  double dissipation_rate = 0;  ///< ∫ 2μ D(u):D(u) dx, D = (∇u + ∇uᵀ)/2, W/m
  double gravity_power = 0;     ///< ∫ ρ g·u dx, W/m
};

/// The integrals of `velocity` (one value per P2 node of `space`, m/s) with the assembly's own rules: degree 5 on
/// straight elements (exact: the integrands have degree ≤ 4), degree 6 on curved ones. So `dissipation_rate` is
/// uᵀKu of the true-stress viscous matrix K (2μ D(u):∇v = 2μ D(u):D(v)) to round-off. `density` kg/m³,
/// `viscosity` Pa·s, `gravity` m/s². @pre velocity.size() == space.p2_node_count().
FlowEnergy flow_energy(const TaylorHoodSpace& space, std::span<const Eigen::Vector2d> velocity, double density,
                       double viscosity, const Eigen::Vector2d& gravity);

}  // namespace cosim::fluid
