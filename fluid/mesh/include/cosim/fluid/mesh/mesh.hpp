// The pore-space mesh: a triangulation of an outer polygon minus polygonal holes (the particle cores),
// with every boundary edge tagged by the marker of the input polygon edge it lies on.
//
// Frames and units: positions in m (SI, 2D, per 1 m depth) in the lab frame. Triangles are counter-clockwise.
// Polygons are counter-clockwise without a repeated closing vertex (docs/architecture.md), holes included:
// the orientation of a hole is its own, the mesher knows which side is fluid.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "cosim/geometry/polygon.hpp"

namespace cosim::fluid {

/// One edge on the boundary of the mesh.
/// Invariant: `a → b` runs with the fluid on its left (counter-clockwise around the outer boundary, clockwise
/// around a hole), so the outward unit normal of the fluid domain is the edge direction rotated by −90°.
struct BoundaryEdge {
  int a, b;    ///< node indices into `Mesh::nodes`
  int marker;  ///< boundary id: the marker of the input polygon edge this edge is (a piece of)
};

/// A conforming triangulation with compact numbering: every node is a corner of at least one triangle.
struct Mesh {
  std::vector<Eigen::Vector2d> nodes;        ///< m
  std::vector<std::array<int, 3>> triangles; ///< node indices, counter-clockwise (positive area)
  std::vector<BoundaryEdge> boundary;        ///< every edge that belongs to exactly one triangle
};

/// The region to mesh: `outer` minus the union of `holes`.
/// Preconditions: simple polygons; holes strictly inside `outer`, pairwise disjoint.
struct Domain {
  geometry::Polygon outer;
  std::vector<int> outer_markers;      ///< marker of outer edge i (vertex i → i+1), size == outer.size()
  std::vector<geometry::Polygon> holes;
  std::vector<int> hole_markers;       ///< one marker per hole (all its edges), size == holes.size()
};

/// Size and shape targets for Delaunay refinement.
struct MeshSizing {
  double max_edge;                     ///< m: upper bound on every triangle's longest edge
  double min_angle_deg = 25;           ///< lower bound on every angle; CGAL guarantees termination up to 20.7°
                                       ///< and 25–30° work in practice for inputs without small input angles
  /// Optional local bound on the longest edge (m) at a point; the effective bound of a triangle is
  /// min(max_edge, size_at(centroid)). Empty: uniform `max_edge`.
  std::function<double(const Eigen::Vector2d&)> size_at = {};
};

/// Meshes `domain` by a CGAL constrained Delaunay triangulation of its edges refined by Delaunay refinement
/// (Ruppert/Shewchuk, CGAL::Delaunay_mesher_2) until `sizing` holds. No triangle lies inside a hole.
/// Throws std::invalid_argument on bad input (too few vertices, marker counts, non-positive sizes, polygons
/// that intersect each other, a hole outside the outer polygon), naming the polygon.
Mesh generate_mesh(const Domain& domain, const MeshSizing& sizing);

}  // namespace cosim::fluid
