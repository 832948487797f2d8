#pragma once
// The box walls as contact partners (half-planes) and the tapping pulses of Sec. 6.

#include "cosim/dem/parameters.hpp"
#include "cosim/scenario/tapping_pulse.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>

namespace cosim::dem {

enum class Wall { floor = 0, left = 1, right = 2, lid = 3 };
inline constexpr std::size_t kWallCount = 4;

/// A wall as the half-plane {x : (x − point)·normal ≤ 0}; `normal` is the unit normal pointing into the box.
struct WallPlane {
  Eigen::Vector2d point;
  Eigen::Vector2d normal;
};
WallPlane wall_plane(Wall wall, const BoxWalls& box);

/// The (dummy) surface velocity of each wall, m/s. Walls never move; this velocity enters the contact law only.
struct WallVelocities {
  Eigen::Vector2d floor = Eigen::Vector2d::Zero();
  Eigen::Vector2d left = Eigen::Vector2d::Zero();
  Eigen::Vector2d right = Eigen::Vector2d::Zero();
  Eigen::Vector2d lid = Eigen::Vector2d::Zero();
  const Eigen::Vector2d& operator[](Wall w) const;
};

/// Force exerted by the particles on each wall, N/m (the opposite of the wall forces on the particles).
using WallForces = std::array<Eigen::Vector2d, kWallCount>;

/// The vertical pulse velocity at time t (m/s): amplitude·sin(π·τ/duration) (half-sine) or amplitude
/// (rectangle) for τ = t − start − k·period in [0, duration), k = 0, 1, … < count; 0 otherwise.
using scenario::pulse_velocity;

/// Wall velocities at time t: the floor (and with TappedWalls::all every wall) moves with pulse_velocity in +y.
WallVelocities wall_velocities(const std::optional<Tapping>& tapping, double t);

}  // namespace cosim::dem
