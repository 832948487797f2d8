// A structured ring (boundary layer) of triangles around a circular hole, inside a CGAL mesh of the rest.
//
// The ring covers R ≤ |x − c| ≤ r_M: `sides` rays at angles 2πj/sides (j = 0 at angle 0, so the points at
// angles 0 and π are nodes when `sides` is even) meet the circles r_0 = R < r_1 < … < r_M; each quadrilateral
// between two rays and two circles is split into two triangles by the diagonal that mirrors across the
// horizontal axis through c (upper half one way, lower half the other), so the ring is symmetric about
// y = c_y. The region outside the polygon of the outer circle r_M is meshed by `generate_mesh` with that
// polygon as a hole; the mesher may split its edges (Steiner points), and the outermost ring triangles
// take those points by a fan, so the result is conforming. The inner circle is the only boundary the ring
// adds: its edges carry `marker`, with the fluid on their left (clockwise around the hole).
//
// Units: m. The circle's nodes are exactly at radius R (up to rounding); an isoparametric space
// (CircularBoundary) curves the inner edges.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"

namespace cosim::fluid {

struct CircleRing {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  double radius = 0;                                 ///< R, m: the hole
  int sides = 0;                                     ///< rays (≥ 8)
  std::vector<double> layer_radii;                   ///< r_1 < … < r_M, m, all > R (M ≥ 1 layers)
  int marker = 0;                                    ///< boundary marker of the circle's edges
};

/// Radii of M layers growing geometrically from the thickness `first` by the factor `growth`: r_k = R + first·(1 +
/// growth + … + growth^{k−1}).
std::vector<double> geometric_layer_radii(double radius, double first, double growth, int layers);

/// Meshes `domain` (its holes and the ring's hole must not overlap) minus the ring's disc r ≤ R: the ring as
/// described above, the rest by `generate_mesh(domain + polygon of r_M, sizing)`. Throws std::invalid_argument
/// on a bad ring (sides < 8, radii not increasing above R, a marker of `domain` reused by nothing else is fine).
Mesh generate_mesh_with_ring(const Domain& domain, const CircleRing& ring, const MeshSizing& sizing);

}  // namespace cosim::fluid
