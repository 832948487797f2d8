// L2 projection of a velocity field onto the discretely divergence-free P2 fields (used after re-meshing, when a
// transferred velocity no longer satisfies the discrete continuity equation).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/navier_stokes.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

/// Solves  M u + C λ = M u_in,  Cᵀ u = 0  with the boundary values of u fixed by the Dirichlet conditions of
/// `boundary_conditions` at time t (TractionFree markers stay free), i.e. the u closest to `velocity` in L2
/// among P2 fields with ∫ q ∇·u = 0 for every P1 q. `velocity` holds one value per P2 node (m/s).
/// Throws std::invalid_argument on a size mismatch or a marker without a condition.
std::vector<Eigen::Vector2d> project_divergence_free(const TaylorHoodSpace& space,
                                                     const std::vector<Eigen::Vector2d>& velocity,
                                                     const std::map<int, BoundaryCondition>& boundary_conditions,
                                                     double t = 0);

}  // namespace cosim::fluid
