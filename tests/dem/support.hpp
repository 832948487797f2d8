#pragma once
// Small builders shared by the DEM tests.
#include "cosim/dem/simulation.hpp"

#include <cmath>
#include <numbers>

namespace cosim::dem::testing {

inline geometry::Polygon rectangle(double width, double height) {
  return {{-width / 2, -height / 2}, {width / 2, -height / 2}, {width / 2, height / 2}, {-width / 2, height / 2}};
}
inline geometry::Polygon square(double a) { return rectangle(a, a); }

inline geometry::Polygon regular_polygon(int corners, double radius, double phase = 0.0) {
  geometry::Polygon p;
  for (int k = 0; k < corners; ++k) {
    const double phi = phase + 2 * std::numbers::pi * k / corners;
    p.emplace_back(radius * std::cos(phi), radius * std::sin(phi));
  }
  return p;
}

/// Material with the paper's Y and ρ, no damping or friction unless set.
inline Material frictionless(double damping = 0.0) {
  Material m;
  m.density = 5000.0;
  m.young = 1.0e6;
  m.damping = damping;
  m.friction = 0.0;
  m.wall_friction = 0.0;
  return m;
}

/// A box so large that the walls never matter, without gravity.
inline Parameters free_space(Material material, double dt) {
  Parameters p;
  p.material = material;
  p.box = {100.0, 100.0, false};
  p.gravity = Eigen::Vector2d::Zero();
  p.dt = dt;
  return p;
}

}  // namespace cosim::dem::testing
