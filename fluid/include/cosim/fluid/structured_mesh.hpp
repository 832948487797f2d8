// Structured triangulations of axis-aligned rectangles, for uniform-refinement convergence studies
// (Poiseuille, Kovasznay, cavity, the manufactured time-order test) where h must halve exactly.
#pragma once

#include <array>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"

namespace cosim::fluid {

/// Boundary markers of a structured rectangle mesh, side by side.
struct RectangleMarkers {
  int bottom = 1;  ///< y = y_min
  int right = 2;   ///< x = x_max
  int top = 3;     ///< y = y_max
  int left = 4;    ///< x = x_min
};

/// The rectangle [lower.x, upper.x] × [lower.y, upper.y] split into nx × ny cells, each cut into two
/// counter-clockwise triangles along alternating diagonals ("criss" pattern: the diagonal direction flips from
/// cell to cell, which keeps the mesh free of a preferred direction). Boundary edges run with the fluid on
/// their left, as `generate_mesh` produces them.
/// Preconditions: nx, ny >= 1 and lower < upper componentwise (throws std::invalid_argument otherwise).
Mesh structured_rectangle_mesh(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, int nx, int ny,
                               const RectangleMarkers& markers = {});

}  // namespace cosim::fluid
