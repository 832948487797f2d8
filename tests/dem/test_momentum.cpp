// Two-body collisions without walls or gravity conserve linear and angular momentum to round-off: the contact
// forces are equal and opposite and act at one point, and the Gear BDF2 (velocity-Verlet) update conserves both
// exactly in exact arithmetic (docs/dem.md).
#include "support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace cosim::dem {
namespace {

struct Momenta {
  Eigen::Vector2d linear;
  double angular;  // about the fixed point (0.5, 0.5)
};

Momenta momenta(const Simulation& sim) {
  Momenta m{Eigen::Vector2d::Zero(), 0.0};
  for (const Particle& p : sim.particles()) {
    m.linear += p.mass * p.velocity;
    m.angular += p.mass * geometry::cross(p.position - Eigen::Vector2d(0.5, 0.5), p.velocity) + p.inertia * p.angular_velocity;
  }
  return m;
}

TEST(Momentum, OffCentreCollisionWithDampingAndFriction) {
  Material material;  // γ = 1.5, μ = 0.3: dissipative, but momentum-conserving
  Parameters params = testing::free_space(material, 2e-6);
  params.box = {1.0, 1.0, false};  // the walls stay far from the collision
  const double r = 0.003;
  std::vector<Particle> particles{
      make_particle(testing::regular_polygon(5, r, 0.1), material.density, {0.5, 0.5}, 0.3, {0.4, 0.05}, 5.0),
      make_particle(testing::regular_polygon(7, 1.2 * r), material.density, {0.509, 0.502}, -0.7, {-0.3, 0.0}, -2.0)};
  Simulation sim(particles, params);
  const Momenta before = momenta(sim);
  int contact_steps = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    contact_steps += sim.contact_count() > 0;
  }
  ASSERT_GT(contact_steps, 100);  // a real collision took place
  const Momenta after = momenta(sim);
  const double p_scale = particles[0].mass * 0.4;
  // Round-off: every position update x += dt·v rounds by up to ε·|x| (|x| ≈ 0.5 m), and the same increment
  // rounds the same way each step, so the error in L = Σ m·x × v grows like steps·ε·|x|·|p|.
  const double l_tolerance = 4.0 * 20000 * std::numeric_limits<double>::epsilon() * 0.5 * p_scale;
  EXPECT_NEAR(after.linear.x(), before.linear.x(), 1e-12 * p_scale);
  EXPECT_NEAR(after.linear.y(), before.linear.y(), 1e-12 * p_scale);
  EXPECT_NEAR(after.angular, before.angular, l_tolerance);
  EXPECT_LT(sim.kinetic_energy(), 0.99 * [&] {
    double e = 0;
    for (const auto& p : particles) e += 0.5 * (p.mass * p.velocity.squaredNorm() + p.inertia * p.angular_velocity * p.angular_velocity);
    return e;
  }());  // and dissipated energy
}

}  // namespace
}  // namespace cosim::dem
