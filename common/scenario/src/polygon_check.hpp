#pragma once
// Is a vertex list a simple convex polygon? (private to cosim::scenario; cosim::geometry is not a dependency
// of the scenario library, so this small check lives here.)

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cosim::scenario::detail {

/// Why `vertices` is not a simple convex polygon with positive area, or nothing when it is one. Either
/// orientation is accepted; collinear consecutive vertices (a straight angle) are accepted; repeated
/// vertices, self-intersection and reflex angles are not. Tolerances are relative to the polygon's size.
std::optional<std::string> convex_polygon_problem(std::span<const Eigen::Vector2d> vertices);

/// Twice the signed area (shoelace formula): > 0 for counter-clockwise vertices.
double twice_signed_area(std::span<const Eigen::Vector2d> vertices);

/// The same polygon in counter-clockwise order (reversed when it was clockwise).
std::vector<Eigen::Vector2d> counter_clockwise(std::vector<Eigen::Vector2d> vertices);

}  // namespace cosim::scenario::detail
