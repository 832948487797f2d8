// `fluid run` names holes that leave no pore space (docs/reliability.md, "Fluid geometry"), at t = 0 and at a step's
// poses, with exit status 2: the three holes of tests/fluid_mesh/data/hydrostatic_holes.yaml in their 2 cm box, hole
// 1 a 3 mm square (angle set to 0, so its vertices are at its position ± 1.5 mm).
#include <gtest/gtest.h>

#include "program_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cosim::reliability_testing::fresh_dir;
using cosim::reliability_testing::kSource;
using cosim::reliability_testing::run_program;

struct Case {
  std::string label;
  std::vector<std::string> sets;
  std::string message;
};

TEST(FluidGeometry, FluidRunNamesHolesThatOverlapReachPastOrTouchAWall) {
  const fs::path dir = fresh_dir("fluid_geometry");
  fs::copy_file(kSource / "tests/fluid_mesh/data/hydrostatic_holes.yaml", dir / "s.yaml");
  const std::vector<Case> cases = {
      // Hole 1's bottom edge at y = 1e-9 m (under 1e-6 of the 2 cm box). Before: meshed for over 2 minutes.
      {"touching the floor",
       {"holes[1].angle=0", "holes[1].position=[0.014,0.001500001]"},
       "s.yaml: holes: hole 1 touches the floor (y = 0): its vertex 0 is at (0.0125, 1e-09) m, 1e-09 m from it (a gap "
       "under 2e-08 m, 1e-06 of the box's larger side, is not meshed) at t = 0"},
      // Hole 1 centred at (3.2, 4.5) mm: its left edge x = 1.7 mm crosses hole 0's edges. Before: "generate_mesh: edge
      // 1 of hole 1 crosses another input edge" (neither the other hole nor where).
      {"overlapping hole 0", {"holes[1].angle=0", "holes[1].position=[0.0032,0.0045]"}, "s.yaml: holes: holes 0 and 1 overlap: "},
      // Moving down at 10 m/s, hole 1 is at y = 7 mm - 10 mm after the first 1 ms step: its vertex 0 at (12.5, -4.5) mm.
      // Before: "the cores move so far in one step (dt = 0.001000 s) that even a fresh mesh inverts; reduce dt".
      {"moved through the floor",
       {"holes[1].angle=0", "holes[1].velocity=[0,-10]"},
       "step 1 (t = 0.001 s): s.yaml: holes: their motion leaves no pore space to mesh: hole 1 reaches past the floor "
       "(y = 0): its vertex 0 is at (0.0125, -0.0045) m"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"run", "s.yaml", "--out", "o.h5", "--force"};
    for (const std::string& set : c.sets) args.insert(args.end(), {"--set", set});
    const auto r = run_program("fluid", args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.label << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.label << "\n" << r.err;
    EXPECT_EQ(r.err.find("reduce dt"), std::string::npos) << c.label << "\n" << r.err;
    EXPECT_EQ(r.err.find("generate_mesh"), std::string::npos) << c.label << "\n" << r.err;
  }
}

}  // namespace
