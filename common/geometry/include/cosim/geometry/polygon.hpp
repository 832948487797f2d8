#pragma once
// Polygons as plain value types on Eigen, and the pure functions on them.
//
// Conventions (docs/architecture.md): 2D, SI units per 1 m depth; a Polygon is counter-clockwise (CCW) with no
// repeated closing vertex. Functions that accept either orientation say so.

#include <Eigen/Core>

#include <span>
#include <vector>

namespace cosim::geometry {

using Vec2 = Eigen::Vector2d;
/// Vertices in order, counter-clockwise, no repeated closing vertex.
using Polygon = std::vector<Vec2>;

/// z-component of the cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// a rotated by +90° (counter-clockwise).
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

/// Shoelace area, > 0 for CCW, < 0 for CW; m² (per 1 m depth: m³). Either orientation accepted.
double signed_area(std::span<const Vec2> polygon);
/// |signed_area|.
double area(std::span<const Vec2> polygon);
/// Area centroid. Either orientation. Precondition: area > 0.
Vec2 centroid(std::span<const Vec2> polygon);
/// Polar second moment of area about `point`, ∫|x − point|² dA (m⁴ per m depth); positive for either
/// orientation. Multiply by the areal density to get the moment of inertia (kg·m²/m).
double second_moment_about(std::span<const Vec2> polygon, const Vec2& point);

/// True for a simple convex polygon of either orientation with at least 3 vertices and non-zero area.
/// Collinear vertices (a straight angle) are accepted; repeated vertices, reversals of direction and
/// self-intersections (e.g. a pentagram, which turns twice) are not. Turns whose |cross| is below
/// 1e-12·(edge lengths product) count as straight.
bool is_convex(std::span<const Vec2> polygon);
/// The same vertices in counter-clockwise order (reversed when the signed area is negative).
Polygon make_ccw(Polygon polygon);

/// The polygon scaled by `ratio` about its centroid: the particle core of the paper's Fig. 3 (ratio ≈ 0.72).
Polygon scaled_about_centroid(std::span<const Vec2> polygon, double ratio);
/// Body frame to world frame: rotate by `angle` (rad, CCW) about the body origin, then translate by `position`.
Polygon to_world(std::span<const Vec2> body, const Vec2& position, double angle);

/// Point-in-polygon (any simple polygon, convex or not, either orientation). The boundary counts as inside:
/// a point within 1e-12 × (bounding-box diagonal) of an edge is inside.
bool contains(std::span<const Vec2> polygon, const Vec2& point);

struct Circle {
  Vec2 center;
  double radius;
};
/// The circle about the centroid through the farthest vertex (not the minimal circle; tight for the
/// near-round particles of Sec. 5.1).
Circle bounding_circle(std::span<const Vec2> polygon);

struct Box {
  Vec2 lo, hi;  ///< lo ≤ hi componentwise
};
/// Axis-aligned bounding box.
Box bounding_box(std::span<const Vec2> polygon);

}  // namespace cosim::geometry
