// Element quality of a triangle mesh: angles, aspect ratio, areas. Pure functions of the node positions.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"

namespace cosim::fluid {

/// A summary over all triangles of a mesh.
struct MeshQuality {
  int triangle_count = 0;
  int node_count = 0;
  int boundary_edge_count = 0;
  double min_angle_deg = 0;      ///< smallest interior angle of any triangle
  double max_angle_deg = 0;      ///< largest interior angle of any triangle
  double max_aspect_ratio = 0;   ///< max over triangles of longest edge / (2√3 · inradius): 1 for equilateral
  double min_area = 0;           ///< m²; ≤ 0 means an inverted or degenerate triangle
  double max_area = 0;           ///< m²
  double total_area = 0;         ///< m², signed sum (equals the domain area for a valid mesh)
  int inverted_count = 0;        ///< triangles with signed area ≤ 0
};

/// Signed area (m²) of triangle (a, b, c): positive when counter-clockwise.
double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// Smallest interior angle (degrees) of the triangle; 0 for a degenerate one.
double min_angle_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// Longest edge / (2√3 · inradius): 1 for an equilateral triangle, ∞ for a degenerate one.
double aspect_ratio(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// Shape quality in [0, 1]: 4√3·A / (sum of squared edge lengths); 1 for equilateral, ≤ 0 when inverted.
double shape_quality(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// The quality of `mesh` at node positions `nodes` (same numbering as mesh.nodes; lets a moved mesh be checked
/// before it is accepted).
MeshQuality measure_quality(const Mesh& mesh, std::span<const Eigen::Vector2d> nodes);

/// The quality of `mesh` at its own node positions.
MeshQuality measure_quality(const Mesh& mesh);

/// Minimum of shape_quality over all triangles at node positions `nodes`.
double min_shape_quality(const Mesh& mesh, std::span<const Eigen::Vector2d> nodes);

}  // namespace cosim::fluid
