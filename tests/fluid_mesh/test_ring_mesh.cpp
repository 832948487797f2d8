// generate_mesh_with_ring (fluid/mesh/include/cosim/fluid/mesh/ring_mesh.hpp): a structured ring glued to the
// CGAL mesh of the rest. Asserted: the area is that of the box minus the inscribed polygon (to round-off), the
// mesh is conforming (every edge in one or two triangles, the one-triangle edges are exactly the box and circle
// edges, with their markers), the circle nodes lie on the circle, every triangle is counter-clockwise, and the
// ring is mirror-symmetric about both axes through the centre — also when the mesher splits the ring's outer
// polygon edges (a size field finer than them).
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "cosim/fluid/mesh/ring_mesh.hpp"

namespace cosim::fluid {
namespace {

constexpr int kBox = 1, kCircle = 7;

Domain box() {
  Domain d;
  d.outer = {{0, 0}, {1, 0}, {1, 0.6}, {0, 0.6}};
  d.outer_markers = {kBox, kBox, kBox, kBox};
  return d;
}

CircleRing ring() {
  CircleRing r;
  r.centre = {0.4, 0.3};
  r.radius = 0.1;
  r.sides = 32;
  r.layer_radii = geometric_layer_radii(r.radius, 0.01, 1.3, 4);
  r.marker = kCircle;
  return r;
}

void expect_valid(const Mesh& mesh, const CircleRing& r) {
  double area = 0;
  std::map<std::pair<int, int>, int> edge_count;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d a = mesh.nodes[t[0]], b = mesh.nodes[t[1]], c = mesh.nodes[t[2]];
    const double twice = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(twice, 0);
    area += 0.5 * twice;
    for (int e = 0; e < 3; ++e) ++edge_count[std::minmax(t[e], t[(e + 1) % 3])];
  }
  const double polygon = 0.5 * r.sides * r.radius * r.radius * std::sin(2 * std::numbers::pi / r.sides);
  EXPECT_NEAR(area, 0.6 - polygon, 1e-14);
  std::set<std::pair<int, int>> single;
  for (const auto& [e, n] : edge_count) {
    EXPECT_LE(n, 2);
    if (n == 1) single.insert(e);
  }
  std::set<std::pair<int, int>> boundary;
  int circle_edges = 0;
  for (const auto& e : mesh.boundary) {
    boundary.insert(std::minmax(e.a, e.b));
    if (e.marker != kCircle) continue;
    ++circle_edges;
    for (int v : {e.a, e.b}) EXPECT_NEAR((mesh.nodes[v] - r.centre).norm(), r.radius, 1e-15);
    // fluid on the left: clockwise around the hole, so (b − a) × (a − c) > 0
    const Eigen::Vector2d d = mesh.nodes[e.b] - mesh.nodes[e.a], out = mesh.nodes[e.a] - r.centre;
    EXPECT_GT(d.x() * out.y() - d.y() * out.x(), 0);
  }
  EXPECT_EQ(circle_edges, r.sides);
  EXPECT_EQ(boundary, single);
  // Mirror symmetry of the ring's own nodes (circles r_0 … r_{M−1}, inside the outer polygon's inscribed circle
  // r_M cos(π/N), where the mesher's points are not): about y = c_y and x = c_x.
  const double inside = r.layer_radii.back() * std::cos(std::numbers::pi / r.sides) - 1e-9;
  std::set<std::pair<long, long>> ring_nodes;
  auto key = [](const Eigen::Vector2d& x) { return std::pair<long, long>(std::lround(x.x() * 1e9), std::lround(x.y() * 1e9)); };
  for (const auto& x : mesh.nodes)
    if ((x - r.centre).norm() < inside) ring_nodes.insert(key(x));
  EXPECT_EQ(ring_nodes.size(), static_cast<std::size_t>(r.sides) * r.layer_radii.size());
  for (const auto& x : mesh.nodes) {
    if ((x - r.centre).norm() >= inside) continue;
    EXPECT_TRUE(ring_nodes.count(key({x.x(), 2 * r.centre.y() - x.y()})));
    EXPECT_TRUE(ring_nodes.count(key({2 * r.centre.x() - x.x(), x.y()})));
  }
}

TEST(RingMesh, ConformingSymmetricRingInsideTheCgalMesh) {
  MeshSizing sizing;
  sizing.max_edge = 0.05;
  sizing.min_angle_deg = 28;
  expect_valid(generate_mesh_with_ring(box(), ring(), sizing), ring());
}

TEST(RingMesh, PointsTheMesherInsertsOnTheRingPolygonAreFannedIn) {
  MeshSizing sizing;
  sizing.max_edge = 0.01;  // finer than the ring's outer polygon edges (2π·0.146/32 ≈ 0.029 m): they get split
  sizing.min_angle_deg = 28;
  const Mesh mesh = generate_mesh_with_ring(box(), ring(), sizing);
  const std::size_t ring_triangles = 2 * 32 * 4;
  const std::size_t cgal_nodes = mesh.nodes.size() - 32 * 4;
  EXPECT_GT(cgal_nodes, 0u);
  int on_polygon = 0;  // CGAL nodes on the outer circle's polygon other than its 32 vertices
  for (const auto& x : mesh.nodes) {
    const double d = (x - ring().centre).norm();
    if (d <= ring().layer_radii.back() + 1e-12 && d > ring().layer_radii.back() * std::cos(std::numbers::pi / 32) - 1e-12 &&
        std::abs(d - ring().layer_radii.back()) > 1e-12)
      ++on_polygon;
  }
  EXPECT_GT(on_polygon, 0) << "the test needs split polygon edges";
  EXPECT_GT(mesh.triangles.size(), ring_triangles);
  expect_valid(mesh, ring());
}

TEST(RingMesh, BadRingsAreRejected) {
  MeshSizing sizing;
  sizing.max_edge = 0.05;
  CircleRing r = ring();
  r.sides = 30;  // not a multiple of 4
  EXPECT_THROW(generate_mesh_with_ring(box(), r, sizing), std::invalid_argument);
  r = ring();
  r.layer_radii = {0.12, 0.11};
  EXPECT_THROW(generate_mesh_with_ring(box(), r, sizing), std::invalid_argument);
}

}  // namespace
}  // namespace cosim::fluid
