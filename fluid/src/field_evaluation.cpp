#include "cosim/fluid/field_evaluation.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/LU>

#include "reference_element.hpp"

namespace cosim::fluid {

std::optional<PointValue> evaluate_at(const TaylorHoodSpace& space, std::span<const double> solution,
                                      const Eigen::Vector2d& x) {
  const auto& nodes = space.mesh().nodes;
  int best = -1;
  double best_violation = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_xi = Eigen::Vector2d::Zero();
  for (int t = 0; t < space.triangle_count(); ++t) {
    const auto& tri = space.mesh().triangles[static_cast<std::size_t>(t)];
    const Eigen::Vector2d a = nodes[tri[0]];
    Eigen::Matrix2d j;
    j.col(0) = nodes[tri[1]] - a;
    j.col(1) = nodes[tri[2]] - a;
    const Eigen::Vector2d xi = j.inverse() * (x - a);
    const double violation = std::max({-xi.x(), -xi.y(), xi.x() + xi.y() - 1.0, 0.0});
    if (violation < best_violation) {
      best_violation = violation;
      best = t;
      best_xi = xi;
      if (violation == 0) break;
    }
  }
  if (best < 0 || best_violation > 1e-10) return std::nullopt;
  const auto phi = reference::p2_values(best_xi);
  const auto psi = reference::p1_values(best_xi);
  const auto& en = space.element_nodes(best);
  const auto& tri = space.mesh().triangles[static_cast<std::size_t>(best)];
  const int n2 = space.p2_node_count();
  PointValue v{Eigen::Vector2d::Zero(), 0.0};
  for (int a = 0; a < 6; ++a) {
    const auto node = static_cast<std::size_t>(en[static_cast<std::size_t>(a)]);
    v.velocity += phi(a) * Eigen::Vector2d(solution[node], solution[node + static_cast<std::size_t>(n2)]);
  }
  for (int k = 0; k < 3; ++k) v.pressure += psi(k) * solution[static_cast<std::size_t>(space.p_dof(tri[static_cast<std::size_t>(k)]))];
  return v;
}

}  // namespace cosim::fluid
