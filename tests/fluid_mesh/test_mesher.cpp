// generate_mesh: exact area, empty holes, angle and size bounds, boundary markers and lengths, topology, errors.
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/fluid/mesh/quality.hpp"
#include "test_domains.hpp"

namespace cosim::fluid {
namespace {

using namespace testing;

// A box with a square, a pentagon (rotated) and a triangle hole: small input angles stay away (60° at least).
Domain three_holes() {
  return box_domain(1.0, 0.8,
                    {regular_polygon(4, 0.1, {0.25, 0.25}, 0.3), regular_polygon(5, 0.12, {0.7, 0.5}, 0.1),
                     regular_polygon(3, 0.08, {0.3, 0.6}, 0.2)});
}

double domain_area(const Domain& d) {
  double area = geometry::area(d.outer);
  for (const auto& h : d.holes) area -= geometry::area(h);
  return area;
}

TEST(Mesher, TotalAreaIsOuterMinusHolesToRoundOff) {
  const Domain d = three_holes();
  const Mesh mesh = generate_mesh(d, {.max_edge = 0.05});
  const MeshQuality q = measure_quality(mesh);
  EXPECT_EQ(q.inverted_count, 0);
  EXPECT_NEAR(q.total_area, domain_area(d), 1e-13 * domain_area(d));
}

TEST(Mesher, NoTriangleCentroidInsideAHole) {
  const Domain d = three_holes();
  const Mesh mesh = generate_mesh(d, {.max_edge = 0.05});
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d c = (mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]]) / 3;
    for (const auto& h : d.holes) ASSERT_FALSE(geometry::contains(h, c));
    ASSERT_TRUE(geometry::contains(d.outer, c));
  }
}

TEST(Mesher, AnglesAndEdgesRespectTheBounds) {
  const Domain d = three_holes();
  for (const double angle : {20.0, 25.0, 30.0}) {
    const MeshSizing sizing{.max_edge = 0.04, .min_angle_deg = angle};
    const Mesh mesh = generate_mesh(d, sizing);
    const MeshQuality q = measure_quality(mesh);
    // CGAL compares sin² of the smallest angle with sin²(bound) in floating point: round-off only.
    EXPECT_GE(q.min_angle_deg, angle - 1e-9) << "bound " << angle;
    double longest = 0;
    for (const auto& t : mesh.triangles)
      for (int i = 0; i < 3; ++i) longest = std::max(longest, (mesh.nodes[t[i]] - mesh.nodes[t[(i + 1) % 3]]).norm());
    EXPECT_LE(longest, sizing.max_edge * (1 + 1e-12));
  }
}

TEST(Mesher, TrianglesAreCounterClockwiseAndNodesCompact) {
  const Mesh mesh = generate_mesh(three_holes(), {.max_edge = 0.05});
  std::vector<int> uses(mesh.nodes.size(), 0);
  for (const auto& t : mesh.triangles) {
    EXPECT_GT(signed_area(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]), 0);
    for (int v : t) ++uses[v];
  }
  for (int u : uses) EXPECT_GT(u, 0);
}

TEST(Mesher, BoundaryEdgesAreExactlyTheEdgesOfOneTriangleWithFluidOnTheLeft) {
  const Mesh mesh = generate_mesh(three_holes(), {.max_edge = 0.05});
  std::map<std::pair<int, int>, int> directed;  // directed triangle edge → count
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  std::set<std::pair<int, int>> boundary_from_topology;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    if (!directed.contains({e.second, e.first})) boundary_from_topology.insert(e);
  }
  std::set<std::pair<int, int>> boundary_listed;
  for (const auto& e : mesh.boundary) boundary_listed.insert({e.a, e.b});  // a → b as in a CCW triangle
  EXPECT_EQ(boundary_listed.size(), mesh.boundary.size());
  EXPECT_EQ(boundary_listed, boundary_from_topology);
  // Euler: V − E + F = 1 − holes for a planar domain with 3 holes.
  const long edges = static_cast<long>(directed.size() + boundary_from_topology.size()) / 2;
  EXPECT_EQ(static_cast<long>(mesh.nodes.size()) - edges + static_cast<long>(mesh.triangles.size()), 1 - 3);
}

TEST(Mesher, BoundaryLengthPerMarkerIsThePolygonPerimeter) {
  const Domain d = three_holes();
  const Mesh mesh = generate_mesh(d, {.max_edge = 0.05});
  std::map<int, double> length;
  for (const auto& e : mesh.boundary) length[e.marker] += (mesh.nodes[e.b] - mesh.nodes[e.a]).norm();
  EXPECT_EQ(length.size(), 4u + 3u);
  EXPECT_NEAR(length[kFloor], 1.0, 1e-14);
  EXPECT_NEAR(length[kRight], 0.8, 1e-14);
  EXPECT_NEAR(length[kTop], 1.0, 1e-14);
  EXPECT_NEAR(length[kLeft], 0.8, 1e-14);
  for (std::size_t h = 0; h < d.holes.size(); ++h)
    EXPECT_NEAR(length[kFirstHole + static_cast<int>(h)], polygon_perimeter(d.holes[h]), 1e-14);
  // Each wall edge lies on its wall line.
  for (const auto& e : mesh.boundary)
    for (int n : {e.a, e.b}) {
      const auto& x = mesh.nodes[n];
      if (e.marker == kFloor) {
        EXPECT_EQ(x.y(), 0.0);
      } else if (e.marker == kRight) {
        EXPECT_EQ(x.x(), 1.0);
      } else if (e.marker == kTop) {
        EXPECT_EQ(x.y(), 0.8);
      } else if (e.marker == kLeft) {
        EXPECT_EQ(x.x(), 0.0);
      }
    }
}

TEST(Mesher, SizeFieldIsRespectedLocally) {
  // Fine (h = 0.01) within 0.2 of the pentagon centre, coarse (0.08) elsewhere.
  const Domain d = three_holes();
  const Eigen::Vector2d centre(0.7, 0.5);
  MeshSizing sizing{.max_edge = 0.08, .min_angle_deg = 25};
  sizing.size_at = [&](const Eigen::Vector2d& x) { return (x - centre).norm() < 0.2 ? 0.01 : 0.08; };
  const Mesh mesh = generate_mesh(d, sizing);
  int fine = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d c = (mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]]) / 3;
    double longest = 0;
    for (int i = 0; i < 3; ++i) longest = std::max(longest, (mesh.nodes[t[i]] - mesh.nodes[t[(i + 1) % 3]]).norm());
    EXPECT_LE(longest, sizing.size_at(c) * (1 + 1e-12));
    if ((c - centre).norm() < 0.2) ++fine;
  }
  // The fine annulus (area π·0.2² − pentagon) at h = 0.01 needs at least area / (√3/4 · h²) triangles.
  const double fine_area = std::numbers::pi * 0.04 - geometry::area(d.holes[1]);
  EXPECT_GT(fine, fine_area / (std::sqrt(3.0) / 4 * 1e-4));
}

TEST(Mesher, RejectsBadInputNamingThePolygon) {
  Domain d = three_holes();
  d.holes[2] = regular_polygon(4, 0.1, {0.3, 0.3}, 0);  // overlaps hole 0
  EXPECT_THROW(
      {
        try {
          generate_mesh(d, {.max_edge = 0.05});
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("hole"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  d = three_holes();
  d.holes[1] = regular_polygon(4, 0.1, {1.5, 0.5});  // outside the box
  EXPECT_THROW(generate_mesh(d, {.max_edge = 0.05}), std::invalid_argument);
  d = three_holes();
  d.holes.push_back(regular_polygon(4, 0.02, {0.25, 0.25}));  // inside hole 0
  d.hole_markers.push_back(200);
  EXPECT_THROW(generate_mesh(d, {.max_edge = 0.05}), std::invalid_argument);
  d = three_holes();
  d.outer_markers.pop_back();
  EXPECT_THROW(generate_mesh(d, {.max_edge = 0.05}), std::invalid_argument);
  EXPECT_THROW(generate_mesh(three_holes(), {.max_edge = -1}), std::invalid_argument);
  EXPECT_THROW(generate_mesh(three_holes(), {.max_edge = 0.05, .min_angle_deg = 40}), std::invalid_argument);
}

// The paper's wide system: 195 cores in 0.06 m × 0.07 m. Reports the meshing time and quality.
TEST(Mesher, WideSystemOf195Cores) {
  const double width = 0.06, height = 0.07;
  const Domain d = box_domain(width, height, grid_of_cores(13, 15, width, height));
  ASSERT_EQ(d.holes.size(), 195u);
  const MeshSizing sizing{.max_edge = 5e-4, .min_angle_deg = 25};
  const auto start = std::chrono::steady_clock::now();
  const Mesh mesh = generate_mesh(d, sizing);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const MeshQuality q = measure_quality(mesh);
  std::printf("wide system: %d triangles, %d nodes, %d boundary edges in %.3f s; min angle %.2f°, max aspect %.3f, "
              "area [%.3g, %.3g] m²\n",
              q.triangle_count, q.node_count, q.boundary_edge_count, seconds, q.min_angle_deg, q.max_aspect_ratio,
              q.min_area, q.max_area);
  EXPECT_NEAR(q.total_area, domain_area(d), 1e-12 * domain_area(d));
  EXPECT_GE(q.min_angle_deg, 25 - 1e-9);
  EXPECT_EQ(q.inverted_count, 0);
}

}  // namespace
}  // namespace cosim::fluid
