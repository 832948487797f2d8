// P2/P1 interpolation of a flow state onto another mesh (see pore_flow_transfer.hpp).
#include "cosim/fluid/pore_flow_transfer.hpp"

#include <stdexcept>
#include <string>

#include "cosim/fluid/mesh/point_locator.hpp"

namespace cosim::fluid {

FlowState transfer_state(const TaylorHoodSpace& from, const FlowState& state, const TaylorHoodSpace& to) {
  if (state.velocity.size() != static_cast<std::size_t>(from.p2_node_count()) ||
      state.pressure.size() != static_cast<std::size_t>(from.vertex_count()))
    throw std::invalid_argument("transfer_state: the state does not match the source space");
  const PointLocator locator(from.mesh(), from.mesh().nodes);
  FlowState out;
  out.velocity.resize(static_cast<std::size_t>(to.p2_node_count()));
  out.pressure.resize(static_cast<std::size_t>(to.vertex_count()));
  for (int k = 0; k < to.p2_node_count(); ++k) {
    const Eigen::Vector2d& x = to.p2_nodes()[static_cast<std::size_t>(k)];
    const auto where = locator.locate(x, 1e-8);
    if (!where)
      throw std::runtime_error("transfer_state: node " + std::to_string(k) + " at (" + std::to_string(x.x()) + ", " +
                               std::to_string(x.y()) + ") lies outside the old mesh");
    const Eigen::Vector3d& l = where->barycentric;
    // P2 basis in barycentric coordinates, local order: corners 0–2, midpoints of edges 0–1, 1–2, 2–0.
    const std::array<double, 6> phi{l[0] * (2 * l[0] - 1), l[1] * (2 * l[1] - 1), l[2] * (2 * l[2] - 1),
                                    4 * l[0] * l[1],       4 * l[1] * l[2],       4 * l[2] * l[0]};
    const auto& nodes = from.element_nodes(where->triangle);
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (int a = 0; a < 6; ++a) u += phi[static_cast<std::size_t>(a)] * state.velocity[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])];
    out.velocity[static_cast<std::size_t>(k)] = u;
    if (k < to.vertex_count()) {
      const auto& corners = from.mesh().triangles[static_cast<std::size_t>(where->triangle)];
      out.pressure[static_cast<std::size_t>(k)] = l[0] * state.pressure[static_cast<std::size_t>(corners[0])] +
                                                  l[1] * state.pressure[static_cast<std::size_t>(corners[1])] +
                                                  l[2] * state.pressure[static_cast<std::size_t>(corners[2])];
    }
  }
  return out;
}

}  // namespace cosim::fluid
