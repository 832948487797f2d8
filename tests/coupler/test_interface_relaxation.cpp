// Aitken relaxation of the implicit coupling (interface_relaxation.hpp) on the added-mass model problem, whose
// fixed point and convergence are known in closed form: H(F) = b − S·F (S = diag(s_k) > 0, s_k > 1 where the
// plain iteration F ← H(F) diverges). The fixed point is F* = b / (1 + s).
#include "cosim/coupler/interface_relaxation.hpp"
#include "cosim/coupler/fluid_load_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::coupler {
namespace {

TEST(AitkenRelaxation, ScalarAddedMassProblemConvergesAtTheSecondUpdate) {
  // One unknown: after one relaxed step with ω_0, Aitken's ω_1 is the secant's 1/(1 + s): F_2 is exact.
  const double b = 2.0, s = 1.5;  // s > 1: F ← H(F) would diverge (|−s| > 1)
  AitkenRelaxation relaxation(0.5, 1e-12);
  std::vector<double> f{0.0};
  int calls = 0;
  while (!relaxation.update(f, {b - s * f[0]})) ASSERT_LT(++calls, 10);
  EXPECT_NEAR(f[0], b / (1 + s), 1e-12);
  EXPECT_EQ(relaxation.iterations(), 3);  // F_0 (residual b), F_1, F_2 = F* (residual ~ 0)
  EXPECT_NEAR(relaxation.omega(), 1 / (1 + s), 1e-12);
}

TEST(AitkenRelaxation, VectorProblemConvergesToTheFixedPointWithinTheTolerance) {
  // Several particles with different slopes: Aitken's single ω is not exact, but it converges (linearly).
  const std::vector<double> b{1.0, -0.5, 0.2}, s{1.2, 0.8, 1.6};
  AitkenRelaxation relaxation(0.5, 1e-10);
  std::vector<double> f(3, 0.0);
  auto h = [&](const std::vector<double>& x) {
    std::vector<double> out(3);
    for (int k = 0; k < 3; ++k) out[k] = b[k] - s[k] * x[k];
    return out;
  };
  int calls = 0;
  while (!relaxation.update(f, h(f))) ASSERT_LT(++calls, 60);
  double error = 0, scale = 0;
  for (int k = 0; k < 3; ++k) {
    error += std::pow(f[k] - b[k] / (1 + s[k]), 2);
    scale += std::pow(b[k] / (1 + s[k]), 2);
  }
  // |r| = |(1 + S)(F − F*)| <= tol·|H(F)| ≈ tol·|F*|: the error is below (1 + max s)/(1 + min s)·tol of F*.
  EXPECT_LT(std::sqrt(error / scale), 2e-10);
}

TEST(FluidLoadSchedule, SlopesAreThoseOfTheExtrapolationAndZeroWhenHeld) {
  FluidLoadSchedule extrapolated(scenario::CouplingForces::extrapolate), held(scenario::CouplingForces::hold);
  for (auto* s : {&extrapolated, &held}) {
    s->push({1.0, {{{1.0, 2.0}, 0.5}}});
    EXPECT_EQ(s->slopes()[0].force, Eigen::Vector2d(0, 0));  // one solution: held
    s->push({1.5, {{{2.0, 1.0}, 0.0}}});
  }
  EXPECT_EQ(extrapolated.slopes()[0].force, Eigen::Vector2d(2.0, -2.0));  // (F_b − F_a)/(t_b − t_a)
  EXPECT_EQ(extrapolated.slopes()[0].torque, -1.0);
  EXPECT_EQ(held.slopes()[0].force, Eigen::Vector2d(0, 0));
  // loads_at(t + m·dt) = loads_at(t) + m·dt·slopes: what the DEM evaluates inside one request.
  const auto a = extrapolated.loads_at(1.6), b = extrapolated.loads_at(1.9);
  EXPECT_NEAR(b[0].force.x(), a[0].force.x() + 0.3 * 2.0, 1e-14);
  EXPECT_NEAR(b[0].torque, a[0].torque - 0.3, 1e-14);
}

}  // namespace
}  // namespace cosim::coupler
