// What sub-cycling costs (issue #5): one fluid solve per k DEM steps, with the fluid load held or linearly
// extrapolated in between. Measured with the drag-law fluid, whose coupled problem has the analytic solution
// v(t) = v_inf (1 - exp(-t / tau)), tau = m / c, for a particle released from rest (real DEM, Gear BDF2).
// Expected (docs/coupling.md): held loads lag on average (k + 1)/2 steps, so the error is proportional to
// (k + 1) dt (first order in dt_f); extrapolated loads give an error of second order in dt_f.
#include "coupler_harness.hpp"

#include "cosim/output/run_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace cosim::coupler::testing {
namespace {

constexpr double kSide = 0.01, kDensity = 2000.0, kFluidDensity = 1000.0, kCoreRatio = 0.72, kC = 10.0, kG = 9.81;
constexpr double kDt = 1e-4;
double mass() { return kDensity * kSide * kSide; }
double tau() { return mass() / kC; }  // 0.02 s
double v_inf() { return -(mass() - kFluidDensity * kCoreRatio * kCoreRatio * kSide * kSide) * kG / kC; }

/// |v(T) - v_exact(T)| / |v_inf| at T = end (default tau) for one coupled run.
double relative_error(int every, const std::string& forces, double end = tau()) {
  TempFolder dir("subcycling-" + std::to_string(every) + forces);
  std::ostringstream s;
  s.precision(17);
  s << one_square_scenario(kSide, 0.5, 0.5, kDt, end, end) << "fluid: {density: " << kFluidDensity
    << ", viscosity: 1.0, mesh_size: 0.01, core_ratio: " << kCoreRatio << "}\n"
    << "coupling: {fluid_solver: drag-law, drag_coefficient: " << kC << ", every: " << every << ", forces: " << forces
    << "}\n";
  const auto scenario = dir.write("s.yaml", s.str());
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 0") << r.err;
  output::RunFileReader file(out);
  const auto last = file.frame(file.frame_count() - 1);
  const double exact = v_inf() * (1.0 - std::exp(-last.time / tau()));
  return std::abs(last.velocity[0].y() - exact) / std::abs(v_inf());
}

TEST(CouplerDragLaw, RealDemReachesTheTerminalVelocityToOnePartInAMillion) {
  // After 30 tau, exp(-30) = 1e-13 of the initial difference is left: the error is that of the fixed point.
  EXPECT_LT(relative_error(1, "hold", 30 * tau()), 1e-6);
  EXPECT_LT(relative_error(4, "extrapolate", 30 * tau()), 1e-6);
}

TEST(CouplerSubcycling, HeldLoadsAreFirstOrderExtrapolatedSecondOrder) {
  std::map<std::pair<int, std::string>, double> e;
  for (const std::string forces : {"hold", "extrapolate"})
    for (int k : {1, 2, 4, 8, 16}) e[{k, forces}] = relative_error(k, forces);
  std::printf("  k   dt_f/tau   error(hold)   error(extrapolate)   (relative to v_inf, at t = tau)\n");
  for (int k : {1, 2, 4, 8, 16})
    std::printf("%3d   %8.4f   %11.3e   %18.3e\n", k, k * kDt / tau(), e[{k, "hold"}], e[{k, "extrapolate"}]);

  // Held: error proportional to the mean lag (k + 1)/2 dt. Observed order against that lag, pairs k -> 2k,
  // with k >= 2 so that the O(dt^2) error of the DEM itself is < 1 % of the coupling error; the next term in
  // lag/tau (<= 4 % at k = 16) bounds the deviation from 1.
  for (int k : {2, 4, 8}) {
    const double order = std::log(e[{2 * k, "hold"}] / e[{k, "hold"}]) / std::log((2.0 * k + 1) / (k + 1));
    EXPECT_NEAR(order, 1.0, 0.1) << "hold, k = " << k << " -> " << 2 * k;
  }
  // Extrapolated: second order in dt_f, where the coupling error dominates (k >= 4).
  for (int k : {4, 8}) {
    const double order = std::log2(e[{2 * k, "extrapolate"}] / e[{k, "extrapolate"}]);
    EXPECT_NEAR(order, 2.0, 0.25) << "extrapolate, k = " << k << " -> " << 2 * k;
  }
  for (int k : {2, 4, 8, 16}) {
    const double extrapolated = e[{k, "extrapolate"}], held = e[{k, "hold"}];
    EXPECT_LT(extrapolated, held) << "k = " << k;
  }
}

}  // namespace
}  // namespace cosim::coupler::testing
