// Lid-driven cavity, Re = 100: centre-line velocities within 2 % (of the lid velocity) of Ghia, Ghia & Shin
// (1982).
#include <gtest/gtest.h>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid {
namespace {

TEST(Cavity, CentreLinesMatchGhiaAtRe100) {
  BenchmarkOptions options;
  options.level = 2;  // 32 × 32 cells, 9539 DOFs
  const BenchmarkResult r = run_cavity(options);
  ASSERT_EQ(r.quantities.size(), 9u);
  for (const auto& q : r.quantities) EXPECT_LT(q.relative_error(), 0.02) << q.name << " = " << q.value;
}

}  // namespace
}  // namespace cosim::fluid
