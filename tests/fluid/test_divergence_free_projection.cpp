// project_divergence_free: the L2 projection onto discretely divergence-free P2 fields.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/fluid/project_divergence_free.hpp"
#include "cosim/fluid/structured_mesh.hpp"
#include "element_geometry.hpp"

namespace cosim::fluid {
namespace {

std::map<int, BoundaryCondition> no_slip() {
  return {{1, RigidBodyMotion{}}, {2, RigidBodyMotion{}}, {3, RigidBodyMotion{}}, {4, RigidBodyMotion{}}};
}

// Discrete divergence max_k |∫ ψ_k ∇·u| over the pressure nodes, by the exact rule on straight elements.
double max_discrete_divergence(const TaylorHoodSpace& space, const std::vector<Eigen::Vector2d>& u) {
  std::vector<double> div(static_cast<std::size_t>(space.vertex_count()), 0.0);
  for (int t = 0; t < space.triangle_count(); ++t) {
    ElementCoordinates coords;
    Eigen::Matrix<double, 6, 2> ue;
    for (int a = 0; a < 6; ++a) {
      const int node = space.element_nodes(t)[a];
      coords.row(a) = space.p2_nodes()[node].transpose();
      ue.row(a) = u[node].transpose();
    }
    for (const auto& q : reference::volume_rule_degree5()) {
      const MappedPoint m = map_point(coords, false, q);
      const Eigen::Matrix2d g = ue.transpose() * m.grad_phi;
      for (int k = 0; k < 3; ++k) div[space.mesh().triangles[t][k]] += q.weight * m.det_j * q.psi(k) * g.trace();
    }
  }
  double worst = 0;
  for (double d : div) worst = std::max(worst, std::abs(d));
  return worst;
}

TEST(ProjectDivergenceFree, KeepsADivergenceFreeFieldUnchanged) {
  // u = (y², x²) is divergence-free and in P2: with its own boundary values it is its own projection.
  const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {1, 1}, 6, 6));
  std::vector<Eigen::Vector2d> u;
  for (const auto& x : space.p2_nodes()) u.emplace_back(x.y() * x.y(), x.x() * x.x());
  const VelocityDirichlet own{[](const Eigen::Vector2d& x, double) { return Eigen::Vector2d(x.y() * x.y(), x.x() * x.x()); }};
  const auto projected = project_divergence_free(space, u, {{1, own}, {2, own}, {3, own}, {4, own}});
  double change = 0;
  for (std::size_t i = 0; i < u.size(); ++i) change = std::max(change, (projected[i] - u[i]).norm());
  EXPECT_LT(change, 1e-12);
}

TEST(ProjectDivergenceFree, RemovesTheGradientPart) {
  // u_in = curl ψ + ∇φ, both zero on the boundary: the projection removes ∇φ (Helmholtz) up to the
  // discretization error, and the result is discretely divergence-free to round-off.
  const auto field = [](const Eigen::Vector2d& x) {
    // curl ψ and ∇φ for ψ = φ = sin²(πx) sin²(πy) / π: both vanish on the boundary of the unit square.
    const double sx = std::sin(M_PI * x.x()), sy = std::sin(M_PI * x.y());
    const double cx = std::cos(M_PI * x.x()), cy = std::cos(M_PI * x.y());
    const Eigen::Vector2d curl(2 * sx * sx * sy * cy, -2 * sx * cx * sy * sy);
    const Eigen::Vector2d grad(2 * sx * cx * sy * sy, 2 * sx * sx * sy * cy);
    return std::pair{curl, grad};
  };
  double previous = 0;
  for (int n : {8, 16}) {
    const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {1, 1}, n, n));
    std::vector<Eigen::Vector2d> u;
    for (const auto& x : space.p2_nodes()) {
      const auto [curl, grad] = field(x);
      u.push_back(curl + grad);
    }
    const auto projected = project_divergence_free(space, u, no_slip());
    EXPECT_LT(max_discrete_divergence(space, projected), 1e-12);
    double err = 0;
    for (std::size_t i = 0; i < u.size(); ++i) err = std::max(err, (projected[i] - field(space.p2_nodes()[i]).first).norm());
    std::printf("  n = %d: max |P u − curl ψ| = %.3e\n", n, err);
    if (previous > 0) {
      EXPECT_LT(err, 0.5 * previous);  // converges to the solenoidal part
    }
    previous = err;
  }
}

}  // namespace
}  // namespace cosim::fluid
