#include "constraints.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cosim::fluid {

Eigen::Vector2d boundary_velocity(const BoundaryCondition& bc, const Eigen::Vector2d& x, double t) {
  return std::visit(
      [&](const auto& c) -> Eigen::Vector2d {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, VelocityDirichlet>) {
          return c.velocity ? c.velocity(x, t) : Eigen::Vector2d::Zero();
        } else if constexpr (std::is_same_v<T, RigidBodyMotion>) {
          const Eigen::Vector2d r = x - c.centre;
          return c.velocity + c.angular_velocity * Eigen::Vector2d(-r.y(), r.x());  // V + ω × (x − x_c)
        } else {
          return Eigen::Vector2d::Zero();
        }
      },
      bc);
}

bool is_dirichlet(const BoundaryCondition& bc) { return !std::holds_alternative<TractionFree>(bc); }

Constraints make_constraints(const TaylorHoodSpace& space, const std::map<int, BoundaryCondition>& conditions) {
  const std::vector<int> markers = space.markers();
  for (int m : markers) {
    if (!conditions.contains(m)) {
      throw std::invalid_argument("Navier-Stokes problem: boundary marker " + std::to_string(m) +
                                  " of the mesh has no boundary condition");
    }
  }
  for (const auto& [m, bc] : conditions) {
    if (!std::binary_search(markers.begin(), markers.end(), m)) {
      throw std::invalid_argument("Navier-Stokes problem: boundary condition for marker " + std::to_string(m) +
                                  ", which is not on the mesh");
    }
  }
  Constraints c;
  c.constrained.assign(static_cast<std::size_t>(space.dof_count()), 0);
  std::vector<int> owner(static_cast<std::size_t>(space.p2_node_count()), -1);
  bool any_free = false;
  for (const auto& [m, bc] : conditions) {  // ascending markers: the first (smallest) Dirichlet marker wins
    if (!is_dirichlet(bc)) {
      any_free = true;
      continue;
    }
    for (int node : space.boundary_nodes(m)) {
      if (owner[static_cast<std::size_t>(node)] < 0) owner[static_cast<std::size_t>(node)] = m;
    }
  }
  for (int node = 0; node < space.p2_node_count(); ++node) {
    if (owner[static_cast<std::size_t>(node)] < 0) continue;
    c.dirichlet_nodes.push_back(node);
    c.dirichlet_marker.push_back(owner[static_cast<std::size_t>(node)]);
    c.constrained[static_cast<std::size_t>(space.u_dof(node))] = 1;
    c.constrained[static_cast<std::size_t>(space.v_dof(node))] = 1;
  }
  if (!any_free) {
    c.pinned_pressure_dof = space.p_dof(0);
    c.constrained[static_cast<std::size_t>(c.pinned_pressure_dof)] = 1;
  }
  return c;
}

void apply_dirichlet_values(const TaylorHoodSpace& space, const Constraints& constraints,
                            const std::map<int, BoundaryCondition>& conditions, double t, std::vector<double>& x) {
  const auto& nodes = space.p2_nodes();
  for (std::size_t k = 0; k < constraints.dirichlet_nodes.size(); ++k) {
    const int node = constraints.dirichlet_nodes[k];
    const Eigen::Vector2d g =
        boundary_velocity(conditions.at(constraints.dirichlet_marker[k]), nodes[static_cast<std::size_t>(node)], t);
    x[static_cast<std::size_t>(space.u_dof(node))] = g.x();
    x[static_cast<std::size_t>(space.v_dof(node))] = g.y();
  }
}

}  // namespace cosim::fluid
