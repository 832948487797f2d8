#include "cosim/fluid/flow_energy.hpp"

#include <cassert>

#include "element_geometry.hpp"
#include "reference_element.hpp"

namespace cosim::fluid {

FlowEnergy flow_energy(const TaylorHoodSpace& space, std::span<const Eigen::Vector2d> velocity, double density,
                       double viscosity, const Eigen::Vector2d& gravity) {
  assert(velocity.size() == static_cast<std::size_t>(space.p2_node_count()));
  const auto& p2 = space.p2_nodes();
  FlowEnergy e;
  for (int t = 0; t < space.triangle_count(); ++t) {
    ElementCoordinates coords;
    Eigen::Matrix<double, 6, 2> u;
    const auto& nodes = space.element_nodes(t);
    for (int a = 0; a < 6; ++a) {
      const auto node = static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)]);
      coords.row(a) = p2[node].transpose();
      u.row(a) = velocity[node].transpose();
    }
    const bool curved = space.is_curved(t);
    for (const auto& q : curved ? reference::volume_rule_degree6() : reference::volume_rule_degree5()) {
      const MappedPoint m = map_point(coords, curved, q);
      const double dv = q.weight * m.det_j;
      const Eigen::Vector2d uh = u.transpose() * q.phi;
      const Eigen::Matrix2d grad = u.transpose() * m.grad_phi;  // (c, d) = ∂u_c/∂x_d
      const Eigen::Matrix2d strain = 0.5 * (grad + grad.transpose());
      e.kinetic += 0.5 * density * uh.squaredNorm() * dv;
      e.dissipation_rate += 2.0 * viscosity * strain.squaredNorm() * dv;
      e.gravity_power += density * gravity.dot(uh) * dv;
    }
  }
  return e;
}

}  // namespace cosim::fluid
