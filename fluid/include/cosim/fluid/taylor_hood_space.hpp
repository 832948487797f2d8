// P2–P1 Taylor–Hood degrees of freedom on a triangle mesh (paper Sec. 3): velocity at the corners and edge
// midpoints, pressure at the corners, with an isoparametric (quadratic) geometry on elements that touch a curved
// boundary.
//
// Numbering (blocked unknowns):
//   P2 nodes     0 .. n_vertices−1 are the mesh nodes; n_vertices .. n_p2−1 the edge midpoints (one per edge);
//   global dofs  [0, n_p2) the x-velocity u, [n_p2, 2 n_p2) the y-velocity v, [2 n_p2, 2 n_p2 + n_vertices) the
//                pressure p at the mesh nodes.
// Element-local order: P2 nodes 0–2 corners (the triangle's CCW order), 3, 4, 5 the midpoints of local edges
// 0–1, 1–2, 2–0; local dofs [u0..u5, v0..v5, p0..p2] (15).
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"

namespace cosim::fluid {

/// A boundary marker whose polygon edges approximate a circle: the P2 mid-edge nodes of its edges are placed
/// on the circle and the elements owning these edges use a quadratic geometry map (isoparametric P2). This
/// removes the O(h²) geometric error of a polygonal cylinder.
struct CircularBoundary {
  int marker;
  Eigen::Vector2d centre;  ///< m
  double radius;           ///< m
};

/// One boundary edge with its P2 nodes.
struct P2BoundaryEdge {
  int triangle;    ///< the triangle owning the edge
  int local_edge;  ///< 0: corners 0–1, 1: 1–2, 2: 2–0 of that triangle
  int marker;
  std::array<int, 3> nodes;  ///< P2 nodes: start, end (fluid on the left of start → end), midpoint
};

class TaylorHoodSpace {
 public:
  static constexpr int kLocalDofs = 15;

  /// Builds the dofs. Throws std::invalid_argument if the mesh is not conforming (an edge with more than two
  /// triangles), a triangle is not counter-clockwise, a boundary edge is not an edge of the mesh, or a node is
  /// unused.
  explicit TaylorHoodSpace(Mesh mesh, std::vector<CircularBoundary> curved = {});

  const Mesh& mesh() const { return mesh_; }
  int vertex_count() const { return static_cast<int>(mesh_.nodes.size()); }
  int p2_node_count() const { return static_cast<int>(p2_nodes_.size()); }
  int triangle_count() const { return static_cast<int>(mesh_.triangles.size()); }
  int dof_count() const { return 2 * p2_node_count() + vertex_count(); }
  int velocity_dof_count() const { return 2 * p2_node_count(); }

  int u_dof(int p2_node) const { return p2_node; }
  int v_dof(int p2_node) const { return p2_node_count() + p2_node; }
  int p_dof(int vertex) const { return 2 * p2_node_count() + vertex; }

  /// Positions of all P2 nodes (m): mesh nodes, then mid-edge nodes (on the circle for curved edges).
  const std::vector<Eigen::Vector2d>& p2_nodes() const { return p2_nodes_; }
  /// The six P2 nodes of triangle t in local order.
  const std::array<int, 6>& element_nodes(int t) const { return element_nodes_[static_cast<std::size_t>(t)]; }
  /// The 15 global dofs of triangle t in local order [u0..u5, v0..v5, p0..p2].
  std::array<int, kLocalDofs> element_dofs(int t) const;
  /// True if triangle t uses the quadratic geometry map (a mid-edge node is off its chord midpoint).
  bool is_curved(int t) const { return curved_[static_cast<std::size_t>(t)] != 0; }

  const std::vector<P2BoundaryEdge>& boundary_edges() const { return boundary_edges_; }
  /// Every marker that appears on the boundary, ascending.
  std::vector<int> markers() const;
  /// The P2 nodes on boundary edges with `marker`, ascending, without duplicates.
  std::vector<int> boundary_nodes(int marker) const;

  /// Moves all P2 nodes (ALE: same topology). `positions` has p2_node_count() entries: the caller places the
  /// mid-edge nodes (at the chord midpoints for straight edges). Elements whose mid nodes are off their chord
  /// midpoints become curved. Throws std::invalid_argument on a size mismatch.
  void set_p2_nodes(std::span<const Eigen::Vector2d> positions);

  /// Mid-edge positions for moved corners: chord midpoints, projected onto the given circles for their markers.
  std::vector<Eigen::Vector2d> p2_nodes_for_vertices(std::span<const Eigen::Vector2d> vertices,
                                                     std::span<const CircularBoundary> curved = {}) const;

 private:
  void update_curved_flags();

  Mesh mesh_;
  std::vector<Eigen::Vector2d> p2_nodes_;
  std::vector<std::array<int, 6>> element_nodes_;
  std::vector<std::array<int, 2>> edge_vertices_;  // edge id → its two mesh nodes
  std::vector<char> curved_;
  std::vector<P2BoundaryEdge> boundary_edges_;
};

}  // namespace cosim::fluid
