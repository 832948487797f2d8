#include "cosim/fluid/structured_mesh.hpp"

#include <stdexcept>
#include <string>

namespace cosim::fluid {

Mesh structured_rectangle_mesh(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, int nx, int ny,
                               const RectangleMarkers& markers) {
  if (nx < 1 || ny < 1) {
    throw std::invalid_argument("structured_rectangle_mesh: nx and ny must be >= 1, got " + std::to_string(nx) +
                                " x " + std::to_string(ny));
  }
  if (!(lower.x() < upper.x() && lower.y() < upper.y())) {
    throw std::invalid_argument("structured_rectangle_mesh: lower corner must be below and left of upper corner");
  }
  Mesh mesh;
  const auto node = [nx](int i, int j) { return j * (nx + 1) + i; };
  mesh.nodes.reserve(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = lower.x() + (upper.x() - lower.x()) * i / nx;
      const double y = lower.y() + (upper.y() - lower.y()) * j / ny;
      mesh.nodes.emplace_back(x, y);
    }
  }
  mesh.triangles.reserve(static_cast<std::size_t>(2 * nx * ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if ((i + j) % 2 == 0) {  // diagonal a–c
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {                 // diagonal b–d
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  }
  // Counter-clockwise around the outer boundary: fluid on the left of every edge.
  for (int i = 0; i < nx; ++i) mesh.boundary.push_back({node(i, 0), node(i + 1, 0), markers.bottom});
  for (int j = 0; j < ny; ++j) mesh.boundary.push_back({node(nx, j), node(nx, j + 1), markers.right});
  for (int i = nx; i > 0; --i) mesh.boundary.push_back({node(i, ny), node(i - 1, ny), markers.top});
  for (int j = ny; j > 0; --j) mesh.boundary.push_back({node(0, j), node(0, j - 1), markers.left});
  return mesh;
}

}  // namespace cosim::fluid
