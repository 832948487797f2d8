// The energy budget of a coupled run (docs/output.md "The energy budget"): a square falls from rest through the
// drag-law fluid (F = −c v + ρ_f A_core (−g), the buoyancy of its core) with the real DEM. The drag law has no
// kinetic energy of its own, so the fluid's budget is: the work of its loads on the particle = the work of gravity
// on the displaced fluid (the buoyancy's power) − its dissipation ∫ c |v|² dt. The DEM books the left side with
// the loads it applied, the coupler the right side by the trapezoid rule over the solves (second order). Between
// solves the DEM applies the last solve's load (`coupling.forces: hold`, a step's lag: first order in dt) or its
// linear extrapolation from the last two (`extrapolate`: second order), so the imbalance falls at order 1 or 2
// (checked on dt/2 and dt/4), while the DEM's own residual is second order either way.
#include "coupler_harness.hpp"

#include "cosim/output/h5_file.hpp"
#include "cosim/output/run_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <tuple>

namespace cosim::coupler::testing {
namespace {

constexpr double kSide = 0.01, kFluidDensity = 1000, kCoreRatio = 0.72, kDrag = 20, kEnd = 0.02;
constexpr std::size_t kColumns = 14;

struct Closure {
  double load_work = 0, gravity_work = 0, dissipation = 0;
  double imbalance() const { return load_work - (gravity_work - dissipation); }
};

Closure falling_square(double dt, const std::string& forces) {
  TempFolder dir("coupled-energy");
  std::ostringstream s;
  s.precision(17);
  s << one_square_scenario(kSide, 0.5, 0.5, dt, kEnd, 1e-3) << "fluid: {density: " << kFluidDensity
    << ", viscosity: 1.0, mesh_size: 0.01, core_ratio: " << kCoreRatio << "}\n"
    << "coupling: {fluid_solver: drag-law, drag_coefficient: " << kDrag
    << ", forces: " << forces << ", dem_executable: " << binary("dem").string() << "}\n";
  const auto scenario = dir.write("s.yaml", s.str());
  const auto out = dir.path() / "run.h5";
  const auto r = run_coupler({"run", scenario.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status.describe(), "exit status 0") << r.err;
  const output::RunFileReader reader(out);
  const std::vector<double> energy = reader.series("energy"), kinetic = reader.series("kinetic_energy");
  const std::size_t rows = reader.series_rows();
  EXPECT_EQ(energy.size(), kColumns * rows);
  EXPECT_EQ(output::H5File::open_read(out).string_attribute("/series", "energy_columns"),
            "kinetic_translational,kinetic_rotational,elastic,tangential_spring,normal_damping,tangential_damping,"
            "sliding,wall_work,contact_model_work,residual,fluid_load_work,fluid_kinetic,viscous_dissipation,"
            "fluid_gravity_work");
  if (energy.size() != kColumns * rows || rows < 2) return {};
  for (std::size_t k = 0; k < rows; ++k) {
    EXPECT_DOUBLE_EQ(energy[kColumns * k] + energy[kColumns * k + 1], kinetic[k]) << "row " << k;
    EXPECT_EQ(energy[kColumns * k + 11], 0.0) << "row " << k;  // the drag law has no kinetic energy
  }
  const double* last = &energy[kColumns * (rows - 1)];
  return {last[10], last[13], last[12]};
}

class CoupledEnergy : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(CoupledEnergy, DragLawFluidLoadWorkIsGravityWorkMinusDissipationAtTheCouplingsOrder) {
  const auto [forces, order] = GetParam();
  const Closure coarse = falling_square(2e-4, forces), medium = falling_square(1e-4, forces),
                fine = falling_square(5e-5, forces);
  for (const Closure& c : {coarse, medium, fine})
    std::printf("  %s: load work %.10e J/m, gravity work %.10e, dissipation %.10e, imbalance %.3e\n",
                forces.c_str(), c.load_work, c.gravity_work, c.dissipation, c.imbalance());
  // The particle reaches most of its terminal speed (m/c = 0.01 s): the dissipation is no small term.
  EXPECT_GT(fine.dissipation, 0.1 * std::abs(fine.load_work));
  const double order_coarse = std::log2(std::abs(coarse.imbalance() / medium.imbalance()));
  const double order_fine = std::log2(std::abs(medium.imbalance() / fine.imbalance()));
  std::printf("  observed orders %.3f, %.3f (expected %.0f)\n", order_coarse, order_fine, order);
  EXPECT_GT(order_fine, order - 0.2);
  EXPECT_LT(order_fine, order + 0.2);
}

INSTANTIATE_TEST_SUITE_P(HeldAndExtrapolatedLoads, CoupledEnergy,
                         ::testing::Values(std::make_tuple(std::string("hold"), 1.0),
                                           std::make_tuple(std::string("extrapolate"), 2.0)));

// Three 4 mm squares stacked on the floor at the step that makes their floor contact chatter (docs/dem.md: a
// period-2 oscillation of the floor force, which `dem run` warns of once): `dem serve` warns of it once too, here in
// a dry `coupler run`, which writes the DEM's ten budget columns.
TEST(CoupledChattering, AChatteringStackIsWarnedOfOnceInACoupledRun) {
  TempFolder dir("coupled-chattering");
  std::ostringstream s;
  s << "time: {end: 0.1, dt: 8.88577e-5}\nbox: {width: 0.02, height: 0.05}\ngravity: [0.0, -9.81]\n"
       "material: {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3}\nparticles: {list: [\n";
  for (const double y : {0.002, 0.006, 0.010})
    s << "  {vertices: [[-0.002,-0.002],[0.002,-0.002],[0.002,0.002],[-0.002,0.002]], position: [0.01, " << y << "]},\n";
  s << "]}\noutput: {interval: 1.0e-3, xdmf: false}\ncoupling: {dem_executable: " << binary("dem").string() << "}\n";
  const auto scenario = dir.write("stack.yaml", s.str());
  const auto r = run_coupler({"run", scenario.string(), "--out", (dir.path() / "run.h5").string()}, dir);
  ASSERT_EQ(r.status.describe(), "exit status 0") << r.err;
  const auto first = r.err.find("contact chattering: the normal force between the floor and particle 0");
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("contact chattering", first + 1), std::string::npos) << r.err;  // once
  const output::RunFileReader reader(dir.path() / "run.h5");
  EXPECT_EQ(reader.series("energy").size(), 10 * reader.series_rows());
}

}  // namespace
}  // namespace cosim::coupler::testing
