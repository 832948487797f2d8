// A square block on the floor under rotated gravity g = 9.81·(sin θ, −cos θ) (an incline of angle θ), μ = 0.3:
// it sticks for tan θ < μ and slides with a = g·(sin θ − μ·cos θ) for tan θ > μ.
#include "support.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cosim::dem {
namespace {

constexpr double kG = 9.81, kMu = 0.3, kSide = 0.01;

struct Track {
  std::vector<double> t, x;
};

Track slide(double tan_theta, double end_time) {
  const double theta = std::atan(tan_theta);
  Material material;  // paper values: Y = 1e6, γ = 1.5, ρ = 5000
  material.friction = kMu;
  material.wall_friction = kMu;
  Parameters params;
  params.material = material;
  params.box = {1.0, 1.0, false};
  params.gravity = kG * Eigen::Vector2d(std::sin(theta), -std::cos(theta));
  params.dt = 1e-5;
  Simulation sim({make_particle(testing::square(kSide), material.density, {0.5, kSide / 2}, 0.0)}, params);
  Track track;
  while (sim.time() < end_time) {
    sim.step();
    if (sim.step_count() % 100 == 0) {
      track.t.push_back(sim.time());
      track.x.push_back(sim.particles()[0].position.x());
    }
  }
  return track;
}

TEST(Incline, SticksBelowTheFrictionAngle) {
  // After the ~10 ms transient in which the tangential spring takes up the load, the block must not creep.
  const Track track = slide(kMu - 0.02, 1.2);
  const auto at = [&](double t) { return track.x[static_cast<std::size_t>(std::lround(t / 1e-3)) - 1]; };
  EXPECT_LT(std::abs(at(1.2) - at(0.2)), 1e-6);
}

TEST(Incline, SlidesWithCoulombAcceleration) {
  const double tan_theta = kMu + 0.02, theta = std::atan(tan_theta);
  const double expected = kG * (std::sin(theta) - kMu * std::cos(theta));
  const Track track = slide(tan_theta, 1.0);
  // Least-squares fit x = c0 + c1·t + c2·t² over t ∈ [0.2, 1.0]; a = 2·c2.
  Eigen::MatrixXd A(0, 3);
  std::vector<double> rhs;
  std::vector<Eigen::Vector3d> rows;
  for (std::size_t k = 0; k < track.t.size(); ++k)
    if (track.t[k] >= 0.2) {
      rows.emplace_back(1.0, track.t[k], track.t[k] * track.t[k]);
      rhs.push_back(track.x[k]);
    }
  A.resize(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    A.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
    b(static_cast<Eigen::Index>(k)) = rhs[k];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  EXPECT_NEAR(2 * c(2), expected, 0.01 * expected);
}

}  // namespace
}  // namespace cosim::dem
