// Domains shared by the fluid_mesh tests: a box with polygonal holes, and a grid of particle cores like the
// paper's "wide" system (0.06 m × 0.07 m, 195 particles, Sec. 5.1, core ratio 0.72, Fig. 3).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/geometry/polygon.hpp"

namespace cosim::fluid::testing {

// Markers of the box walls: floor, right, top, left (counter-clockwise from the origin); holes from 100.
inline constexpr int kFloor = 1, kRight = 2, kTop = 3, kLeft = 4, kFirstHole = 100;

inline geometry::Polygon box(double width, double height) {
  return {{0, 0}, {width, 0}, {width, height}, {0, height}};
}

inline Domain box_domain(double width, double height, std::vector<geometry::Polygon> holes) {
  Domain d{box(width, height), {kFloor, kRight, kTop, kLeft}, std::move(holes), {}};
  for (std::size_t h = 0; h < d.holes.size(); ++h) d.hole_markers.push_back(kFirstHole + static_cast<int>(h));
  return d;
}

/// Regular n-gon of circumradius r about c, first vertex at angle phase; counter-clockwise.
inline geometry::Polygon regular_polygon(int n, double r, Eigen::Vector2d c, double phase = 0) {
  geometry::Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * std::numbers::pi * i / n;
    p.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

inline double polygon_perimeter(const geometry::Polygon& p) {
  double length = 0;
  for (std::size_t i = 0; i < p.size(); ++i) length += (p[(i + 1) % p.size()] - p[i]).norm();
  return length;
}

/// The cores of `columns × rows` particles on a regular grid filling a width × height box: polygons with
/// 5–9 corners inscribed in ellipses (semi-axes 1.2 : 1 of a radius that fills the cell), corners jittered by
/// ±10 % of the radius (paper Sec. 5.1), random orientation, scaled by core_ratio about the centroid.
inline std::vector<geometry::Polygon> grid_of_cores(int columns, int rows, double width, double height,
                                                  double core_ratio = 0.72, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> corners(5, 9);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1), angle(0, 2 * std::numbers::pi);
  const double dx = width / columns, dy = height / rows;
  const double radius = 0.5 * std::min(dx, dy) / 1.2 * 0.95;  // the major semi-axis fits the cell
  std::vector<geometry::Polygon> cores;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const Eigen::Vector2d c((i + 0.5) * dx, (j + 0.5) * dy);
      const int n = corners(rng);
      const double phi = angle(rng);
      geometry::Polygon p;
      for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        const double r = radius * (1 + jitter(rng));
        const Eigen::Vector2d local(1.2 * r * std::cos(t), r * std::sin(t));
        p.push_back(c + Eigen::Vector2d(std::cos(phi) * local.x() - std::sin(phi) * local.y(),
                                        std::sin(phi) * local.x() + std::cos(phi) * local.y()));
      }
      cores.push_back(geometry::scaled_about_centroid(p, core_ratio));
    }
  return cores;
}

}  // namespace cosim::fluid::testing
