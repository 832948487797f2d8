#pragma once
// A rigid convex polygonal particle (paper Sec. 2): its outline in the body frame and its state.

#include "cosim/geometry/polygon.hpp"

#include <Eigen/Core>

namespace cosim::dem {

/// Units per 1 m depth: mass kg/m, inertia kg·m²/m. Frames: `body` is the outline in the body frame, CCW,
/// with the centroid at the origin; the world outline is position + R(angle)·body (R the CCW rotation).
struct Particle {
  geometry::Polygon body;                          ///< m, body frame about the centroid, CCW, convex
  double mass = 0.0;                               ///< kg/m
  double inertia = 0.0;                            ///< kg·m²/m, about the centroid
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, centroid, world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, of the centroid
  double angle = 0.0;                              ///< rad, CCW body→world rotation
  double angular_velocity = 0.0;                   ///< rad/s, CCW positive
};

/// A particle of areal density `density` (kg/m³ per 1 m depth, i.e. kg/m² of outline area) from an outline given
/// in any body frame: the outline is re-centred on its centroid c and `position` (where the given body origin
/// sits) becomes the centroid's world position, position + R(angle)·c, so the world outline is unchanged. The
/// velocity given is that of the body origin; the centroid moves with velocity + ω × R(angle)·c.
/// Throws std::invalid_argument if the outline is not convex, or has more than geometry::kMaxVertices vertices.
Particle make_particle(geometry::Polygon outline, double density, const Eigen::Vector2d& position, double angle,
                       const Eigen::Vector2d& velocity = Eigen::Vector2d::Zero(), double angular_velocity = 0.0);

/// The world-frame outline of a particle.
geometry::Polygon world_outline(const Particle& particle);

}  // namespace cosim::dem
