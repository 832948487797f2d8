#pragma once
// A small, exactly known run: two particles (a triangle and a square) over a few frames, for the run-file tests.
#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "cosim/output/run_file.hpp"

namespace cosim::output::testing {

inline ParticleShapes two_particles() {
  ParticleShapes shapes;
  // A right triangle and a unit square, body frame about their centroids (values exact in binary).
  shapes.vertices = {{-0.25, -0.25}, {0.5, -0.25}, {-0.25, 0.5},            // triangle
                     {-0.5, -0.5},   {0.5, -0.5},  {0.5, 0.5},   {-0.5, 0.5}};  // square
  shapes.offsets = {0, 3, 7};
  shapes.mass = {2812.5, 5000.0};
  shapes.inertia = {70.3125, 833.25};
  return shapes;
}

// The state of frame f: values that depend on f and the particle so that a mix-up cannot go unseen.
struct FrameState {
  std::vector<Eigen::Vector2d> position, velocity;
  std::vector<double> angle, angular_velocity;
  double time;
  std::int64_t step;
  ParticleFrame view() const { return {time, step, position, angle, velocity, angular_velocity}; }
};

inline FrameState frame_state(int f) {
  FrameState s;
  s.time = 0.001 * f;
  s.step = 100 * f;
  for (int i = 0; i < 2; ++i) {
    s.position.emplace_back(0.01 * f + i, 0.5 - 0.02 * f * i);
    s.velocity.emplace_back(0.5 * f, -1.5 * i);
    s.angle.push_back(0.25 * f + i);
    s.angular_velocity.push_back(-2.0 * f + i);
  }
  return s;
}

inline SeriesSample series_sample(int r) {
  return {0.0005 * r, 50 * r, {0.03 + 0.001 * r, 0.1 - 0.002 * r}, 1.0e-3 * r, -9.81 * r};
}

}  // namespace cosim::output::testing
