#include "cosim/fluid/project_divergence_free.hpp"

#include <stdexcept>
#include <string>

#include "constraints.hpp"
#include "sparse_lu.hpp"
#include "system_assembly.hpp"

namespace cosim::fluid {

std::vector<Eigen::Vector2d> project_divergence_free(const TaylorHoodSpace& space,
                                                     const std::vector<Eigen::Vector2d>& velocity,
                                                     const std::map<int, BoundaryCondition>& boundary_conditions,
                                                     double t) {
  if (static_cast<int>(velocity.size()) != space.p2_node_count()) {
    throw std::invalid_argument("project_divergence_free: velocity has " + std::to_string(velocity.size()) +
                                " entries, expected " + std::to_string(space.p2_node_count()) + " (one per P2 node)");
  }
  const Constraints constraints = make_constraints(space, boundary_conditions);
  const SystemPattern pattern = build_system_pattern(space, constraints.constrained);
  // The projection is the kernel's system with ρ = 1, μ = 0, a0/Δt = 1, no convection and history h = −u_in:
  // residual ∫ (u − u_in)·φ − λ ∇·φ,  −∫ ψ ∇·u. One linear solve from u = 0 (Dirichlet values imposed).
  std::vector<Eigen::Vector2d> history(velocity.size()), zero(velocity.size(), Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < velocity.size(); ++i) history[i] = -velocity[i];
  std::vector<double> x(static_cast<std::size_t>(space.dof_count()), 0.0);
  const int n2 = space.p2_node_count();
  for (int i = 0; i < n2; ++i) {
    x[static_cast<std::size_t>(i)] = velocity[static_cast<std::size_t>(i)].x();
    x[static_cast<std::size_t>(n2 + i)] = velocity[static_cast<std::size_t>(i)].y();
  }
  apply_dirichlet_values(space, constraints, boundary_conditions, t, x);
  AssemblyInput input;
  input.solution = x;
  input.convecting = &zero;
  input.history = &history;
  input.coefficients.density = 1;
  input.coefficients.viscosity = 0;
  input.coefficients.time_coefficient = 1;
  input.coefficients.newton_term = false;
  std::vector<double> residual, values;
  assemble_system(space, pattern, input, residual, &values);
  std::vector<double> rhs(residual.size()), delta(residual.size());
  for (std::size_t i = 0; i < residual.size(); ++i) rhs[i] = constraints.constrained[i] ? 0.0 : -residual[i];
  SparseLu lu(pattern.size, pattern.col_start, pattern.row_index);
  lu.factor(values);
  lu.solve(rhs, delta);
  std::vector<Eigen::Vector2d> out(velocity.size());
  for (int i = 0; i < n2; ++i) {
    out[static_cast<std::size_t>(i)] = {x[static_cast<std::size_t>(i)] + delta[static_cast<std::size_t>(i)],
                                        x[static_cast<std::size_t>(n2 + i)] + delta[static_cast<std::size_t>(n2 + i)]};
  }
  return out;
}

}  // namespace cosim::fluid
