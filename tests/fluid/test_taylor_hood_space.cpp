// Dof numbering of the Taylor–Hood space and the structured mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/fluid/structured_mesh.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {
namespace {

TEST(StructuredMesh, CountsAndOrientation) {
  const Mesh mesh = structured_rectangle_mesh({0, 0}, {2, 1}, 4, 3);
  EXPECT_EQ(mesh.nodes.size(), 5u * 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u * 4u * 3u);
  EXPECT_EQ(mesh.boundary.size(), 2u * (4u + 3u));
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d a = mesh.nodes[t[0]], b = mesh.nodes[t[1]], c = mesh.nodes[t[2]];
    const double signed_area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    EXPECT_GT(signed_area, 0);
    area += signed_area;
  }
  EXPECT_NEAR(area, 2.0, 1e-14);
  // Fluid on the left of each boundary edge: the outward normal (edge turned −90°) points away from the centre.
  for (const auto& e : mesh.boundary) {
    const Eigen::Vector2d d = mesh.nodes[e.b] - mesh.nodes[e.a];
    const Eigen::Vector2d outward(d.y(), -d.x());
    const Eigen::Vector2d mid = 0.5 * (mesh.nodes[e.a] + mesh.nodes[e.b]);
    EXPECT_GT(outward.dot(mid - Eigen::Vector2d(1, 0.5)), 0);
  }
}

TEST(StructuredMesh, RejectsBadInput) {
  EXPECT_THROW(structured_rectangle_mesh({0, 0}, {1, 1}, 0, 2), std::invalid_argument);
  EXPECT_THROW(structured_rectangle_mesh({1, 0}, {0, 1}, 2, 2), std::invalid_argument);
}

TEST(TaylorHoodSpace, DofCountsFollowEuler) {
  const int n = 6;
  const TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {1, 1}, n, n));
  const int vertices = (n + 1) * (n + 1);
  const int edges = 3 * n * n + 2 * n;  // V − E + T = 1 with T = 2n²
  EXPECT_EQ(space.vertex_count(), vertices);
  EXPECT_EQ(space.p2_node_count(), vertices + edges);
  EXPECT_EQ(space.dof_count(), 2 * (vertices + edges) + vertices);
  EXPECT_EQ(space.boundary_nodes(1).size(), static_cast<std::size_t>(2 * n + 1));
  EXPECT_EQ(space.markers(), (std::vector<int>{1, 2, 3, 4}));
  // Mid-edge nodes sit at the edge midpoints; no element is curved.
  for (int t = 0; t < space.triangle_count(); ++t) {
    EXPECT_FALSE(space.is_curved(t));
    const auto& nodes = space.element_nodes(t);
    const auto& p = space.p2_nodes();
    EXPECT_LT((p[nodes[3]] - 0.5 * (p[nodes[0]] + p[nodes[1]])).norm(), 1e-15);
    EXPECT_LT((p[nodes[4]] - 0.5 * (p[nodes[1]] + p[nodes[2]])).norm(), 1e-15);
    EXPECT_LT((p[nodes[5]] - 0.5 * (p[nodes[2]] + p[nodes[0]])).norm(), 1e-15);
  }
}

TEST(TaylorHoodSpace, CircularBoundaryPutsNodesOnTheCircle) {
  // A 16-gon hole of radius 0.4 declared circular: every P2 node of its edges (corners included) lies on the
  // circle, and the elements owning its edges use the quadratic map.
  Domain domain;
  domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  domain.outer_markers = {1, 1, 1, 1};
  geometry::Polygon hole;
  for (int k = 0; k < 16; ++k) hole.emplace_back(0.4 * std::cos(2 * M_PI * k / 16), 0.4 * std::sin(2 * M_PI * k / 16));
  domain.holes = {hole};
  domain.hole_markers = {7};
  MeshSizing sizing;
  sizing.max_edge = 0.1;
  const TaylorHoodSpace space(generate_mesh(domain, sizing), {CircularBoundary{7, {0, 0}, 0.4}});
  int curved = 0;
  for (int t = 0; t < space.triangle_count(); ++t) curved += space.is_curved(t);
  EXPECT_GE(curved, 16);
  for (int node : space.boundary_nodes(7)) EXPECT_NEAR(space.p2_nodes()[static_cast<std::size_t>(node)].norm(), 0.4, 1e-15);
}

TEST(TaylorHoodSpace, RejectsClockwiseTriangles) {
  Mesh mesh = structured_rectangle_mesh({0, 0}, {1, 1}, 1, 1);
  std::swap(mesh.triangles[0][1], mesh.triangles[0][2]);
  EXPECT_THROW(TaylorHoodSpace{mesh}, std::invalid_argument);
}

}  // namespace
}  // namespace cosim::fluid
