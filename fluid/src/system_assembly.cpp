#include "system_assembly.hpp"

#include <algorithm>

namespace cosim::fluid {

void assemble_system(const TaylorHoodSpace& space, const SystemPattern& pattern, const AssemblyInput& input,
                     std::vector<double>& residual, std::vector<double>* values) {
  residual.assign(static_cast<std::size_t>(space.dof_count()), 0.0);
  if (values != nullptr) values->assign(static_cast<std::size_t>(pattern.nonzeros()), 0.0);
  const auto& x = input.solution;
  const auto& p2 = space.p2_nodes();
  const int n2 = space.p2_node_count();
  ElementCoordinates coords;
  ElementFields fields;
  ElementVector r_e;
  ElementMatrix j_e;
  for (int t = 0; t < space.triangle_count(); ++t) {
    const auto& nodes = space.element_nodes(t);
    const auto dofs = space.element_dofs(t);
    for (int a = 0; a < 6; ++a) {
      const auto node = static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)]);
      coords.row(a) = p2[node].transpose();
      fields.velocity(a, 0) = x[node];
      fields.velocity(a, 1) = x[node + static_cast<std::size_t>(n2)];
      const Eigen::Vector2d c = input.convecting != nullptr ? (*input.convecting)[node]
                                                            : Eigen::Vector2d(fields.velocity.row(a).transpose());
      const Eigen::Vector2d w = input.mesh_velocity != nullptr ? (*input.mesh_velocity)[node] : Eigen::Vector2d::Zero();
      fields.convecting.row(a) = (c - w).transpose();
      const Eigen::Vector2d h = input.history != nullptr ? (*input.history)[node] : Eigen::Vector2d::Zero();
      fields.history.row(a) = h.transpose();
    }
    for (int k = 0; k < 3; ++k) fields.pressure(k) = x[static_cast<std::size_t>(dofs[12 + static_cast<std::size_t>(k)])];
    r_e.setZero();
    if (values != nullptr) j_e.setZero();
    navier_stokes_element(coords, space.is_curved(t), fields, input.coefficients, r_e, values != nullptr ? &j_e : nullptr);
    for (int i = 0; i < 15; ++i) residual[static_cast<std::size_t>(dofs[static_cast<std::size_t>(i)])] += r_e(i);
    if (values != nullptr) {
      const auto scatter = pattern.element_scatter(t);
      double* v = values->data();
      const double* je = j_e.data();  // column-major, as the scatter map
      for (int k = 0; k < 225; ++k) {
        const std::int32_t pos = scatter[static_cast<std::size_t>(k)];
        if (pos >= 0) v[pos] += je[k];
      }
    }
  }
  if (values != nullptr) {
    for (std::int64_t pos : pattern.constrained_diagonal) (*values)[static_cast<std::size_t>(pos)] = 1.0;
  }
}

}  // namespace cosim::fluid
