#include "cosim/dem/particle.hpp"

#include "cosim/geometry/intersection.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::dem {

Particle make_particle(geometry::Polygon outline, double density, const Eigen::Vector2d& position, double angle,
                       const Eigen::Vector2d& velocity, double angular_velocity) {
  if (!geometry::is_convex(outline))
    throw std::invalid_argument("particle outline is not a convex polygon with at least 3 vertices");
  if (outline.size() > geometry::kMaxVertices)
    throw std::invalid_argument("particle outline has " + std::to_string(outline.size()) +
                                " vertices; at most " + std::to_string(geometry::kMaxVertices) + " are supported");
  if (!(density > 0.0)) throw std::invalid_argument("particle density must be > 0");
  outline = geometry::make_ccw(std::move(outline));
  const Eigen::Vector2d c = geometry::centroid(outline);
  for (auto& v : outline) v -= c;
  Particle p;
  p.body = std::move(outline);
  p.mass = density * geometry::area(p.body);
  p.inertia = density * geometry::second_moment_about(p.body, Eigen::Vector2d::Zero());
  const Eigen::Rotation2Dd rotation(angle);
  const Eigen::Vector2d offset = rotation * c;  // body origin → centroid, world frame
  p.position = position + offset;
  p.angle = angle;
  p.velocity = velocity + angular_velocity * geometry::perp(offset);
  p.angular_velocity = angular_velocity;
  return p;
}

geometry::Polygon world_outline(const Particle& particle) {
  return geometry::to_world(particle.body, particle.position, particle.angle);
}

}  // namespace cosim::dem
