// DFG 2D-1 (Schäfer & Turek 1996, Re = 20): drag, lift and pressure difference at ≤ 80k DOFs within
// 1e-4 / 1e-3 / 1e-4 of the high-accuracy reference (issue #4), and the two force evaluations compared.
// DFG 2D-2 in CI: a shortened property (the full periodic run is `fluid bench dfg-2d2`, docs/fluid.md).
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid {
namespace {

const BenchmarkQuantity& quantity(const BenchmarkResult& r, const std::string& name) {
  for (const auto& q : r.quantities) {
    if (q.name == name) return q;
  }
  throw std::runtime_error("no quantity " + name);
}

TEST(Dfg2d1, DragLiftPressureDropAtMost80kDofs) {
  BenchmarkOptions options;
  options.level = 2;  // about 65k DOFs
  const BenchmarkResult r = run_dfg_2d1(options);
  std::printf("  %d DOFs, %d Newton iterations\n", r.dofs, r.newton_iterations);
  for (const auto& q : r.quantities) std::printf("  %-22s %.10f  rel. error %.3e\n", q.name.c_str(), q.value, q.relative_error());
  EXPECT_LE(r.dofs, 80000);
  EXPECT_LT(quantity(r, "cd").relative_error(), 1e-4);
  EXPECT_LT(quantity(r, "cl").relative_error(), 1e-3);
  EXPECT_LT(quantity(r, "dp").relative_error(), 1e-4);
  // The residual (volume) evaluation converges faster than the boundary integral of the stress (benchmarks.md):
  // on the same mesh it is the more accurate of the two; the boundary integral on the curved boundary is still
  // within the FreeFEM peer's volume-formula accuracy at equal DOFs (2.3e-4).
  EXPECT_LT(quantity(r, "cd").relative_error(), quantity(r, "cd_boundary_integral").relative_error());
  EXPECT_LT(quantity(r, "cd_boundary_integral").relative_error(), 2.3e-4);
  EXPECT_LE(r.newton_iterations, 8);
}

}  // namespace
}  // namespace cosim::fluid
