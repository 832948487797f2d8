// Hold and linear extrapolation of fluid loads between fluid solves: exact on linear data.
#include "cosim/coupler/fluid_load_schedule.hpp"

#include <gtest/gtest.h>

namespace cosim::coupler {
namespace {

using scenario::CouplingForces;

FluidSample sample(double t, double fx, double fy, double torque) { return {t, {{{fx, fy}, torque}}}; }

TEST(FluidLoadSchedule, HoldReturnsTheLatestSolution) {
  FluidLoadSchedule s(CouplingForces::hold);
  EXPECT_TRUE(s.empty());
  s.push(sample(0.0, 1.0, 2.0, 3.0));
  s.push(sample(0.5, 2.0, 4.0, 5.0));
  const auto loads = s.loads_at(0.75);
  ASSERT_EQ(loads.size(), 1u);
  EXPECT_EQ(loads[0].force, Eigen::Vector2d(2.0, 4.0));
  EXPECT_EQ(loads[0].torque, 5.0);
}

TEST(FluidLoadSchedule, ExtrapolationIsExactForLoadsLinearInTime) {
  // F(t) = (1 + 2t, -3t), torque 4 - t: the extrapolation from t = 0.25, 0.5 must give F(0.875) exactly.
  auto f = [](double t) { return sample(t, 1.0 + 2.0 * t, -3.0 * t, 4.0 - t); };
  FluidLoadSchedule s(CouplingForces::extrapolate);
  s.push(f(0.25));
  s.push(f(0.5));
  const auto loads = s.loads_at(0.875);
  const auto expected = f(0.875).loads[0];
  EXPECT_DOUBLE_EQ(loads[0].force.x(), expected.force.x());
  EXPECT_DOUBLE_EQ(loads[0].force.y(), expected.force.y());
  EXPECT_DOUBLE_EQ(loads[0].torque, expected.torque);
}

TEST(FluidLoadSchedule, ExtrapolationHoldsWhileOnlyOneSolutionExists) {
  FluidLoadSchedule s(CouplingForces::extrapolate);
  s.push(sample(0.0, 1.0, 2.0, 3.0));
  EXPECT_EQ(s.loads_at(1.0)[0].force, Eigen::Vector2d(1.0, 2.0));
}

}  // namespace
}  // namespace cosim::coupler
