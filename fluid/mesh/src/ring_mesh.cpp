// generate_mesh_with_ring (ring_mesh.hpp): a structured ring of triangles around a circle, glued to a CGAL mesh of
// the rest of the domain along the polygon of the ring's outer circle.
#include "cosim/fluid/mesh/ring_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace cosim::fluid {
namespace {

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

void check_ring(const CircleRing& ring) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("generate_mesh_with_ring: " + what); };
  if (ring.sides < 8 || ring.sides % 4 != 0)
    fail("sides must be a multiple of 4 and at least 8 (a ring symmetric about both axes), got " +
         std::to_string(ring.sides));
  if (!(ring.radius > 0)) fail("radius must be > 0 m, got " + std::to_string(ring.radius));
  if (ring.layer_radii.empty()) fail("at least one layer is needed");
  double previous = ring.radius;
  for (std::size_t k = 0; k < ring.layer_radii.size(); ++k) {
    if (!(ring.layer_radii[k] > previous))
      fail("layer radius " + std::to_string(k + 1) + " (" + std::to_string(ring.layer_radii[k]) +
           " m) is not above the one inside it (" + std::to_string(previous) + " m)");
    previous = ring.layer_radii[k];
  }
}

}  // namespace

std::vector<double> geometric_layer_radii(double radius, double first, double growth, int layers) {
  std::vector<double> radii;
  double r = radius, thickness = first;
  for (int k = 0; k < layers; ++k) {
    r += thickness;
    radii.push_back(r);
    thickness *= growth;
  }
  return radii;
}

Mesh generate_mesh_with_ring(const Domain& domain, const CircleRing& ring, const MeshSizing& sizing) {
  check_ring(ring);
  const int n = ring.sides;
  const int layers = static_cast<int>(ring.layer_radii.size());
  auto ray = [&](int j) {
    const double a = 2 * std::numbers::pi * j / n;
    return Eigen::Vector2d(std::cos(a), std::sin(a));
  };
  const double r_outer = ring.layer_radii.back();

  // 1. The rest of the domain, with the outer circle's polygon as a hole under a marker nobody else uses.
  int glue_marker = ring.marker;
  for (int m : domain.outer_markers) glue_marker = std::max(glue_marker, m);
  for (int m : domain.hole_markers) glue_marker = std::max(glue_marker, m);
  ++glue_marker;
  Domain outside = domain;
  geometry::Polygon polygon;
  for (int j = 0; j < n; ++j) polygon.push_back(ring.centre + r_outer * ray(j));
  outside.holes.push_back(polygon);
  outside.hole_markers.push_back(glue_marker);
  Mesh mesh = generate_mesh(outside, sizing);

  // 2. The mesh nodes on that polygon: its vertices, and the points the mesher inserted on its edges.
  std::vector<int> polygon_node(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<std::pair<double, int>>> edge_points(static_cast<std::size_t>(n));  // (s along edge, node)
  const double tolerance = 1e-9 * r_outer;
  std::map<int, bool> seen;
  for (const BoundaryEdge& e : mesh.boundary) {
    if (e.marker != glue_marker) continue;
    for (int node : {e.a, e.b}) {
      if (seen[node]) continue;
      seen[node] = true;
      const Eigen::Vector2d d = mesh.nodes[static_cast<std::size_t>(node)] - ring.centre;
      double angle = std::atan2(d.y(), d.x());
      if (angle < 0) angle += 2 * std::numbers::pi;
      const int j = std::clamp(static_cast<int>(std::floor(angle * n / (2 * std::numbers::pi))), 0, n - 1);
      bool is_vertex = false;
      for (int v : {j, (j + 1) % n}) {
        if ((mesh.nodes[static_cast<std::size_t>(node)] - polygon[static_cast<std::size_t>(v)]).norm() <= tolerance) {
          polygon_node[static_cast<std::size_t>(v)] = node;
          is_vertex = true;
        }
      }
      if (is_vertex) continue;
      const Eigen::Vector2d a = polygon[static_cast<std::size_t>(j)], b = polygon[static_cast<std::size_t>((j + 1) % n)];
      const double s = (mesh.nodes[static_cast<std::size_t>(node)] - a).dot(b - a) / (b - a).squaredNorm();
      edge_points[static_cast<std::size_t>(j)].emplace_back(s, node);
    }
  }
  for (int j = 0; j < n; ++j) {
    if (polygon_node[static_cast<std::size_t>(j)] < 0)
      throw std::logic_error("generate_mesh_with_ring: polygon vertex " + std::to_string(j) + " missing from the mesh");
    std::sort(edge_points[static_cast<std::size_t>(j)].begin(), edge_points[static_cast<std::size_t>(j)].end());
  }

  // 3. Ring nodes of the circles r_0 = R … r_{M−1}; circle M is the polygon above.
  const int base = static_cast<int>(mesh.nodes.size());
  for (int k = 0; k < layers; ++k) {
    const double r = k == 0 ? ring.radius : ring.layer_radii[static_cast<std::size_t>(k - 1)];
    for (int j = 0; j < n; ++j) mesh.nodes.push_back(ring.centre + r * ray(j));
  }
  auto node = [&](int k, int j) {
    j %= n;
    return k == layers ? polygon_node[static_cast<std::size_t>(j)] : base + k * n + j;
  };

  // 4. Two triangles per quadrilateral (a_j, b_j, b_{j+1}, a_{j+1}) (counter-clockwise; a inner, b outer); the
  //    diagonal a_j–b_{j+1} in the first and third quadrants, a_{j+1}–b_j in the second and fourth: the ring is
  //    mirror-symmetric about both axes through c, and the inner nodes at angles 0, π/2, π, 3π/2 each have both
  //    diagonals (four triangles; the P1 pressure there is as well determined as anywhere). On the outermost
  //    layer the triangle on the polygon edge b_j → b_{j+1} is a fan over the points inserted on that edge.
  const std::size_t first_ring_triangle = mesh.triangles.size();
  for (int k = 0; k < layers; ++k) {
    for (int j = 0; j < n; ++j) {
      const int a0 = node(k, j), a1 = node(k, j + 1), b0 = node(k + 1, j), b1 = node(k + 1, j + 1);
      const int quadrant = 4 * j / n;
      const bool from_a0 = quadrant % 2 == 0;  // diagonal a_j–b_{j+1}, else a_{j+1}–b_j
      const int apex = from_a0 ? a0 : a1;      // the inner corner of the triangle on the outer edge b_j b_{j+1}
      mesh.triangles.push_back(from_a0 ? std::array<int, 3>{a0, b1, a1} : std::array<int, 3>{a0, b0, a1});
      std::vector<int> chain = {b0};
      if (k + 1 == layers)
        for (const auto& [s, p] : edge_points[static_cast<std::size_t>(j)]) chain.push_back(p);
      chain.push_back(b1);
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) mesh.triangles.push_back({apex, chain[i], chain[i + 1]});
    }
  }
  for (std::size_t t = first_ring_triangle; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (!(signed_area(mesh.nodes[static_cast<std::size_t>(tri[0])], mesh.nodes[static_cast<std::size_t>(tri[1])],
                      mesh.nodes[static_cast<std::size_t>(tri[2])]) > 0))
      throw std::invalid_argument("generate_mesh_with_ring: a ring triangle is not counter-clockwise (the ring's "
                                  "points inserted by the mesher are too close to the inner circle: thicker layers)");
  }

  // 5. Boundary: the polygon edges become interior; the inner circle runs clockwise (fluid on the left).
  std::erase_if(mesh.boundary, [glue_marker](const BoundaryEdge& e) { return e.marker == glue_marker; });
  for (int j = 0; j < n; ++j) mesh.boundary.push_back({node(0, j + 1), node(0, j), ring.marker});
  return mesh;
}

}  // namespace cosim::fluid
