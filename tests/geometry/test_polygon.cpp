// Polygon measures against hand-computed values.
#include "cosim/geometry/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cosim::geometry {
namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(Polygon, AreaOfRectangleAndTriangle) {
  const Polygon r = rectangle(1, 2, 4, 4);  // 3 × 2
  EXPECT_DOUBLE_EQ(signed_area(r), 6.0);
  const Polygon cw(r.rbegin(), r.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -6.0);
  EXPECT_DOUBLE_EQ(area(cw), 6.0);
  EXPECT_DOUBLE_EQ(area(Polygon{{0, 0}, {4, 0}, {0, 3}}), 6.0);
  EXPECT_EQ(signed_area(Polygon{{0, 0}, {1, 1}}), 0.0);
}

TEST(Polygon, AreaFarFromOriginKeepsPrecision) {
  // Sides 2^-10 and 2^-9 at 10^6 from the origin: all coordinates exact in binary, area exactly 2^-19.
  const Polygon r = rectangle(1e6, 1e6, 1e6 + 0x1p-10, 1e6 + 0x1p-9);
  EXPECT_NEAR(area(r), 0x1p-19, 0x1p-19 * 1e-12);
}

TEST(Polygon, CentroidOfTriangleAndLShape) {
  const Vec2 c = centroid(Polygon{{0, 0}, {3, 0}, {0, 6}});
  EXPECT_DOUBLE_EQ(c.x(), 1.0);
  EXPECT_DOUBLE_EQ(c.y(), 2.0);
  // L: unit squares at (0..2)×(0..1) and (0..1)×(1..2): area 3, centroid (5/6, 5/6).
  const Polygon l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Vec2 cl = centroid(l);
  EXPECT_NEAR(cl.x(), 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(cl.y(), 5.0 / 6.0, 1e-15);
}

TEST(Polygon, SecondMomentOfRectangle) {
  // Rectangle a × b about its centre: (a³b + ab³)/12; about a corner add A·d² (parallel axis).
  const double a = 3, b = 2;
  const Polygon r = rectangle(0, 0, a, b);
  const double about_centre = (a * a * a * b + a * b * b * b) / 12.0;
  EXPECT_NEAR(second_moment_about(r, {1.5, 1.0}), about_centre, 1e-13);
  EXPECT_NEAR(second_moment_about(r, {0, 0}), about_centre + a * b * (1.5 * 1.5 + 1.0), 1e-13);
  const Polygon cw(r.rbegin(), r.rend());
  EXPECT_NEAR(second_moment_about(cw, {1.5, 1.0}), about_centre, 1e-13);
}

TEST(Polygon, SecondMomentOfRegularPolygonApproachesDisk) {
  // Regular n-gon of circumradius R: J = n R⁴ sin(2π/n)(2 + cos(2π/n))/12 (exact), → π R⁴/2.
  const int n = 7;
  const double R = 0.5;
  Polygon p;
  for (int k = 0; k < n; ++k) p.emplace_back(R * std::cos(2 * std::numbers::pi * k / n), R * std::sin(2 * std::numbers::pi * k / n));
  const double t = 2 * std::numbers::pi / n;
  EXPECT_NEAR(second_moment_about(p, {0, 0}), n * std::pow(R, 4) * std::sin(t) * (2 + std::cos(t)) / 12.0, 1e-15);
  Polygon fine;
  for (int k = 0; k < 2000; ++k) fine.emplace_back(R * std::cos(2 * std::numbers::pi * k / 2000), R * std::sin(2 * std::numbers::pi * k / 2000));
  EXPECT_NEAR(second_moment_about(fine, {0, 0}), std::numbers::pi * std::pow(R, 4) / 2, 1e-5 * std::pow(R, 4));
}

TEST(Polygon, ConvexityChecks) {
  EXPECT_TRUE(is_convex(rectangle(0, 0, 1, 1)));
  const Polygon sq = rectangle(0, 0, 1, 1);
  EXPECT_TRUE(is_convex(Polygon(sq.rbegin(), sq.rend())));                   // CW accepted
  EXPECT_TRUE(is_convex(Polygon{{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}));  // collinear vertex accepted
  EXPECT_FALSE(is_convex(Polygon{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));  // L shape
  EXPECT_FALSE(is_convex(Polygon{{0, 0}, {1, 0}, {1, 0}, {1, 1}}));                  // repeated vertex
  EXPECT_FALSE(is_convex(Polygon{{0, 0}, {1, 0}}));
  EXPECT_FALSE(is_convex(Polygon{{0, 0}, {1, 0}, {2, 0}}));  // zero area
  EXPECT_FALSE(is_convex(Polygon{{0, 0}, {2, 0}, {1, 0}, {1, 1}}));  // doubles back
  Polygon star;  // pentagram: every turn has the same sign but the outline winds twice
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(4 * std::numbers::pi * k / 5), std::sin(4 * std::numbers::pi * k / 5));
  EXPECT_FALSE(is_convex(star));
}

TEST(Polygon, MakeCcwReversesClockwise) {
  const Polygon sq = rectangle(0, 0, 1, 1);
  EXPECT_GT(signed_area(make_ccw(Polygon(sq.rbegin(), sq.rend()))), 0.0);
  EXPECT_EQ(make_ccw(sq), sq);
}

TEST(Polygon, ScaledAboutCentroidScalesAreaByRatioSquared) {
  const Polygon r = rectangle(0, 0, 2, 2);
  const Polygon core = scaled_about_centroid(r, 0.72);
  EXPECT_NEAR(area(core), 4.0 * 0.72 * 0.72, 1e-14);
  EXPECT_NEAR((centroid(core) - Vec2(1, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((core[0] - Vec2(0.28, 0.28)).norm(), 0.0, 1e-15);
}

TEST(Polygon, ToWorldRotatesThenTranslates) {
  const Polygon body{{1, 0}, {0, 1}, {-1, 0}};
  const Polygon w = to_world(body, {10, 20}, std::numbers::pi / 2);
  EXPECT_NEAR((w[0] - Vec2(10, 21)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((w[1] - Vec2(9, 20)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((w[2] - Vec2(10, 19)).norm(), 0.0, 1e-14);
}

TEST(Polygon, ContainsWithBoundaryInside) {
  const Polygon sq = rectangle(0, 0, 1, 1);
  EXPECT_TRUE(contains(sq, {0.5, 0.5}));
  EXPECT_TRUE(contains(sq, {1.0, 0.5}));  // on an edge
  EXPECT_TRUE(contains(sq, {0.0, 0.0}));  // on a vertex
  EXPECT_TRUE(contains(sq, {1.0 + 1e-14, 0.5}));   // within the 1e-12 tolerance
  EXPECT_FALSE(contains(sq, {1.0 + 1e-9, 0.5}));
  EXPECT_FALSE(contains(sq, {-0.5, 0.5}));
  const Polygon l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // non-convex
  EXPECT_TRUE(contains(l, {0.5, 1.5}));
  EXPECT_FALSE(contains(l, {1.5, 1.5}));
}

TEST(Polygon, BoundingCircleAndBox) {
  const Polygon r = rectangle(0, 0, 4, 2);
  const Circle c = bounding_circle(r);
  EXPECT_NEAR((c.center - Vec2(2, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.radius, std::sqrt(5.0), 1e-15);
  const Box b = bounding_box(Polygon{{1, -1}, {3, 2}, {-2, 0}});
  EXPECT_EQ(b.lo, Vec2(-2, -1));
  EXPECT_EQ(b.hi, Vec2(3, 2));
}

}  // namespace
}  // namespace cosim::geometry
