#include "cosim/dem/walls.hpp"

#include <cmath>

namespace cosim::dem {

WallPlane wall_plane(Wall wall, const BoxWalls& box) {
  switch (wall) {
    case Wall::floor: return {{0.0, 0.0}, {0.0, 1.0}};
    case Wall::left: return {{0.0, 0.0}, {1.0, 0.0}};
    case Wall::right: return {{box.width, 0.0}, {-1.0, 0.0}};
    case Wall::lid: return {{0.0, box.height}, {0.0, -1.0}};
  }
  return {{0.0, 0.0}, {0.0, 1.0}};
}

const Eigen::Vector2d& WallVelocities::operator[](Wall w) const {
  switch (w) {
    case Wall::floor: return floor;
    case Wall::left: return left;
    case Wall::right: return right;
    case Wall::lid: return lid;
  }
  return floor;
}

WallVelocities wall_velocities(const std::optional<Tapping>& tapping, double t) {
  WallVelocities v;
  if (!tapping) return v;
  const Eigen::Vector2d up(0.0, pulse_velocity(*tapping, t));
  v.floor = up;
  if (tapping->walls == TappedWalls::all) v.left = v.right = v.lid = up;
  return v;
}

}  // namespace cosim::dem
