// Triangle quality measures and the mesh quality report.
#include "cosim/fluid/mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cosim::fluid {

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  return 0.5 * (ab.x() * ac.y() - ab.y() * ac.x());
}

double min_angle_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // The smallest angle is opposite the shortest edge; atan2 of |cross| and dot is accurate at all angles.
  const std::array<Eigen::Vector2d, 3> p{a, b, c};
  double smallest = 180;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
    const double angle = std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
    smallest = std::min(smallest, angle * 180 / std::numbers::pi);
  }
  return smallest;
}

namespace {
double max_angle_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const std::array<Eigen::Vector2d, 3> p{a, b, c};
  double largest = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
    largest = std::max(largest, std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) * 180 / std::numbers::pi);
  }
  return largest;
}
}  // namespace

double aspect_ratio(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area = std::abs(signed_area(a, b, c));
  if (area == 0) return std::numeric_limits<double>::infinity();
  const double inradius = 2 * area / (la + lb + lc);
  return std::max({la, lb, lc}) / (2 * std::sqrt(3.0) * inradius);
}

double shape_quality(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double sum_sq = (b - c).squaredNorm() + (c - a).squaredNorm() + (a - b).squaredNorm();
  return 4 * std::sqrt(3.0) * signed_area(a, b, c) / sum_sq;
}

MeshQuality measure_quality(const Mesh& mesh, std::span<const Eigen::Vector2d> nodes) {
  MeshQuality q;
  q.triangle_count = static_cast<int>(mesh.triangles.size());
  q.node_count = static_cast<int>(nodes.size());
  q.boundary_edge_count = static_cast<int>(mesh.boundary.size());
  if (mesh.triangles.empty()) return q;
  q.min_angle_deg = 180;
  q.min_area = std::numeric_limits<double>::infinity();
  q.max_area = -std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const auto &a = nodes[t[0]], &b = nodes[t[1]], &c = nodes[t[2]];
    const double area = signed_area(a, b, c);
    q.total_area += area;
    q.min_area = std::min(q.min_area, area);
    q.max_area = std::max(q.max_area, area);
    if (area <= 0) ++q.inverted_count;
    q.min_angle_deg = std::min(q.min_angle_deg, min_angle_deg(a, b, c));
    q.max_angle_deg = std::max(q.max_angle_deg, max_angle_deg(a, b, c));
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, aspect_ratio(a, b, c));
  }
  return q;
}

MeshQuality measure_quality(const Mesh& mesh) { return measure_quality(mesh, mesh.nodes); }

double min_shape_quality(const Mesh& mesh, std::span<const Eigen::Vector2d> nodes) {
  double worst = 1;
  for (const auto& t : mesh.triangles) worst = std::min(worst, shape_quality(nodes[t[0]], nodes[t[1]], nodes[t[2]]));
  return worst;
}

}  // namespace cosim::fluid
