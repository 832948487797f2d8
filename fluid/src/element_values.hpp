// The local values of one element gathered from a global solution vector (u block, v block, p block): the six
// P2 node positions, the P2 velocities and the three P1 corner pressures.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "cosim/fluid/taylor_hood_space.hpp"
#include "element_geometry.hpp"

namespace cosim::fluid {

struct ElementValues {
  ElementCoordinates coords;           ///< row a: position of local P2 node a, m
  Eigen::Matrix<double, 6, 2> u;       ///< row a: velocity (u, v) at local P2 node a, m/s
  Eigen::Vector3d p;                   ///< pressure at the three corners, Pa
};

inline ElementValues gather_element_values(const TaylorHoodSpace& space, std::span<const double> solution, int t) {
  const auto n2 = static_cast<std::size_t>(space.p2_node_count());
  const auto& p2 = space.p2_nodes();
  const auto& nodes = space.element_nodes(t);
  const auto& tri = space.mesh().triangles[static_cast<std::size_t>(t)];
  ElementValues e;
  for (int a = 0; a < 6; ++a) {
    const auto node = static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)]);
    e.coords.row(a) = p2[node].transpose();
    e.u(a, 0) = solution[node];
    e.u(a, 1) = solution[node + n2];
  }
  for (int k = 0; k < 3; ++k) e.p(k) = solution[static_cast<std::size_t>(space.p_dof(tri[static_cast<std::size_t>(k)]))];
  return e;
}

}  // namespace cosim::fluid
