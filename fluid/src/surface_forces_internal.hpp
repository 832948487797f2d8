// The two evaluations of the hydrodynamic force on a boundary marker (see surface_forces.hpp).
#pragma once

#include <span>

#include <Eigen/Core>

#include "cosim/fluid/surface_forces.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

/// Eqs. (6)–(8) by 5-point Gauss quadrature along every edge of `marker` (on the curved edge for
/// isoparametric elements), with ∇u and p taken from the owning element. Fills pressure, viscous and torques.
SurfaceForces boundary_integral_forces(const TaylorHoodSpace& space, std::span<const double> solution,
                                       double viscosity, int marker, const Eigen::Vector2d& about);

/// F = −Σ_{i ∈ Γ} R_i over the P2 nodes of `marker` (momentum rows of the unconstrained residual), and the
/// torque −Σ (x_i − about) × R_i. Fills f.residual and f.torque_residual.
void residual_forces(const TaylorHoodSpace& space, std::span<const double> residual, int marker,
                     const Eigen::Vector2d& about, SurfaceForces& f);

}  // namespace cosim::fluid
