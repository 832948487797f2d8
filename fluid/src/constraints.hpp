// Which dofs the boundary conditions fix, and their values: Dirichlet velocity nodes (VelocityDirichlet,
// RigidBodyMotion), and the pinned pressure when no boundary is traction-free.
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/navier_stokes.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

struct Constraints {
  std::vector<char> constrained;          ///< per global dof
  std::vector<int> dirichlet_nodes;       ///< P2 nodes with prescribed velocity
  std::vector<int> dirichlet_marker;      ///< the marker whose condition sets each of them (smallest wins)
  int pinned_pressure_dof = -1;           ///< −1 if some boundary is traction-free
};

/// Throws std::invalid_argument naming the marker if a mesh marker has no condition or a condition's marker
/// is not on the mesh.
Constraints make_constraints(const TaylorHoodSpace& space, const std::map<int, BoundaryCondition>& conditions);

/// Writes the Dirichlet velocities at time t into the global vector x.
void apply_dirichlet_values(const TaylorHoodSpace& space, const Constraints& constraints,
                            const std::map<int, BoundaryCondition>& conditions, double t, std::vector<double>& x);

}  // namespace cosim::fluid
