// PointLocator: barycentric coordinates reproduce the point, points in holes are not found, and P1 transfer of a
// linear field between two different meshes of the same domain is exact.
#include <random>

#include <gtest/gtest.h>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/fluid/mesh/point_locator.hpp"
#include "test_domains.hpp"

namespace cosim::fluid {
namespace {

using namespace testing;

Domain two_holes() {
  return box_domain(1.0, 0.7, {regular_polygon(5, 0.15, {0.3, 0.35}, 0.2), regular_polygon(7, 0.12, {0.72, 0.4})});
}

TEST(PointLocator, BarycentricCoordinatesReproduceThePoint) {
  const Domain d = two_holes();
  const Mesh mesh = generate_mesh(d, {.max_edge = 0.04});
  const PointLocator locator(mesh, mesh.nodes);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0, 1.0), uy(0, 0.7);
  int found = 0, in_holes = 0;
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector2d x(ux(rng), uy(rng));
    const bool in_hole = geometry::contains(d.holes[0], x) || geometry::contains(d.holes[1], x);
    const auto where = locator.locate(x);
    if (in_hole) {
      ++in_holes;
      // Points a little inside a hole are not snapped: only round-off distances are.
      bool near_edge = false;
      for (const auto& h : d.holes)
        for (std::size_t i = 0; i < h.size(); ++i) {
          const Eigen::Vector2d e = h[(i + 1) % h.size()] - h[i];
          near_edge |= std::abs(geometry::cross(e, x - h[i])) / e.norm() < 1e-6;
        }
      if (!near_edge) {
        EXPECT_FALSE(where.has_value());
      }
      continue;
    }
    ASSERT_TRUE(where.has_value()) << x.transpose();
    ++found;
    const auto& t = mesh.triangles[where->triangle];
    EXPECT_GE(where->barycentric.minCoeff(), 0);
    EXPECT_NEAR(where->barycentric.sum(), 1, 1e-15);
    const Eigen::Vector2d back = where->barycentric[0] * mesh.nodes[t[0]] + where->barycentric[1] * mesh.nodes[t[1]] +
                                 where->barycentric[2] * mesh.nodes[t[2]];
    EXPECT_LT((back - x).norm(), 1e-14);
  }
  EXPECT_GT(found, 4000);
  EXPECT_GT(in_holes, 0);
}

TEST(PointLocator, LinearFieldTransfersExactlyBetweenMeshes) {
  const Domain d = two_holes();
  const Mesh coarse = generate_mesh(d, {.max_edge = 0.06});
  const Mesh fine = generate_mesh(d, {.max_edge = 0.02, .min_angle_deg = 30});
  auto field = [](const Eigen::Vector2d& x) { return 2.0 - 3.0 * x.x() + 0.5 * x.y(); };
  std::vector<double> values;
  for (const auto& x : coarse.nodes) values.push_back(field(x));
  const PointLocator locator(coarse, coarse.nodes);
  for (const auto& x : fine.nodes) {
    const auto where = locator.locate(x);
    ASSERT_TRUE(where.has_value()) << "fine node " << x.transpose() << " not in the coarse mesh";
    const auto& t = coarse.triangles[where->triangle];
    const double interpolated = where->barycentric[0] * values[t[0]] + where->barycentric[1] * values[t[1]] +
                                where->barycentric[2] * values[t[2]];
    EXPECT_NEAR(interpolated, field(x), 1e-13);
  }
}

}  // namespace
}  // namespace cosim::fluid
