// Schäfer & Turek (1996) "flow around a cylinder", 2D cases 2D-1, 2D-2, 2D-3 (benchmarks.md).
//
// Channel [0, 2.2] × [0, 0.41], cylinder centre (0.2, 0.2), D = 0.1, ρ = 1, ν = μ = 1e-3. Markers: 1 inflow
// (x = 0), 2 walls, 3 outflow (x = 2.2, do-nothing), 4 cylinder (no-slip, isoparametric circle).
// c_D = 2 F_x/(ρ Ū² D), c_L = 2 F_y/(ρ Ū² D); Δp = p(0.15, 0.2) − p(0.25, 0.2) (two mesh vertices).
#include <cmath>
#include <cstdio>
#include <string>

#include "benchmark_support.hpp"
#include "cosim/fluid/field_evaluation.hpp"
#include "cosim/fluid/mesh/ring_mesh.hpp"

namespace cosim::fluid {

using bench_support::add_quantity;
using bench_support::add_step;
using bench_support::Clock;
using bench_support::seconds_since;

namespace {

constexpr double kLength = 2.2, kHeight = 0.41, kDiameter = 0.1, kViscosity = 1e-3;
const Eigen::Vector2d kCentre(0.2, 0.2);
constexpr int kInflow = 1, kWall = 2, kOutflow = 3, kCylinder = 4;

/// Level 1 (23,892 DOFs, the size of the 22k comparison with the FreeFEM peer): a structured ring around the
/// cylinder (ring_mesh.hpp): 96 rays, 9 layers from 2 mm growing by 1.2 (r_M = 0.0916 m, last layer 8.6 mm,
/// arc spacing there 6.0 mm), then CGAL with the local size h_M + 0.3 d (d beyond r_M) up to 0.05. Chosen from
/// 25 ring candidates at 20k–34k DOFs (docs/fluid.md, "The level-1 ring mesh").
Mesh dfg_ring_mesh(const Domain& channel) {
  CircleRing ring;
  ring.centre = kCentre;
  ring.radius = 0.5 * kDiameter;
  ring.sides = 96;
  ring.layer_radii = geometric_layer_radii(ring.radius, 0.002, 1.2, 9);
  ring.marker = kCylinder;
  const double r_outer = ring.layer_radii.back();
  const double h_ring = 2 * M_PI * r_outer / ring.sides;  // arc spacing of the outermost circle
  const double h_far = 0.05, grading = 0.3;
  MeshSizing sizing;
  sizing.max_edge = h_far;
  sizing.min_angle_deg = 28;
  sizing.size_at = [h_ring, h_far, grading, r_outer](const Eigen::Vector2d& x) {
    const double d = std::max(0.0, (x - kCentre).norm() - r_outer);
    return std::min(h_far, h_ring + grading * d);
  };
  return generate_mesh_with_ring(channel, ring, sizing);
}

/// Mesh of level L ≠ 1: the cylinder polygon has 24·2^L sides (vertices at angles 0 and π, so the Δp points are
/// nodes); the local size h_c + 0.15 d grows with the distance d from the cylinder up to 0.08/2^L in the far
/// field. About 65k and 250k DOFs at levels 2, 3 (the grading chosen by a parameter study at level 2:
/// docs/fluid.md). Level 1 is the ring mesh above.
Mesh dfg_mesh(int level) {
  Domain domain;
  domain.outer = {{0, 0}, {kLength, 0}, {kLength, kHeight}, {0, kHeight}};
  domain.outer_markers = {kWall, kOutflow, kWall, kInflow};
  if (level == 1) return dfg_ring_mesh(domain);
  const int sides = 24 << level;
  const double h_cylinder = M_PI * kDiameter / sides;
  const double h_far = 0.08 / (1 << level);
  const double grading = 0.15;  // growth of the local size with the distance from the cylinder
  geometry::Polygon circle;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * k / sides;
    circle.push_back(kCentre + 0.5 * kDiameter * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  domain.holes = {circle};
  domain.hole_markers = {kCylinder};
  MeshSizing sizing;
  sizing.max_edge = h_far;
  sizing.min_angle_deg = 28;
  sizing.size_at = [h_cylinder, h_far, grading](const Eigen::Vector2d& x) {
    const double d = std::max(0.0, (x - kCentre).norm() - 0.5 * kDiameter);
    return std::min(h_far, h_cylinder + grading * d);
  };
  return generate_mesh(domain, sizing);
}

NavierStokesProblem dfg_problem(std::function<double(double)> u_max_of_t) {
  NavierStokesProblem problem;
  problem.density = 1;
  problem.viscosity = kViscosity;
  const RigidBodyMotion no_slip{};
  problem.boundary_conditions = {
      {kInflow, VelocityDirichlet{[u_max_of_t](const Eigen::Vector2d& x, double t) {
         return Eigen::Vector2d(4 * u_max_of_t(t) * x.y() * (kHeight - x.y()) / (kHeight * kHeight), 0.0);
       }}},
      {kWall, no_slip},
      {kOutflow, TractionFree{}},
      {kCylinder, no_slip}};
  return problem;
}

struct DfgSetup {
  NavierStokesSolver solver;
  double mesh_seconds;
};

DfgSetup make_dfg(int level, std::function<double(double)> u_max_of_t, const BenchmarkOptions& bench) {
  const auto start = Clock::now();
  TaylorHoodSpace space(dfg_mesh(level), {CircularBoundary{kCylinder, kCentre, 0.5 * kDiameter}});
  const double mesh_seconds = seconds_since(start);
  SolverOptions options;
  options.linearization = bench.linearization;
  options.linear_solver = bench.linear_solver;
  return {NavierStokesSolver(std::move(space), dfg_problem(std::move(u_max_of_t)), options), mesh_seconds};
}

struct Coefficients { double cd, cl, cd_boundary, cl_boundary, dp; };

Coefficients coefficients(const NavierStokesSolver& solver, double u_mean) {
  const SurfaceForces f = solver.surface_forces(kCylinder, kCentre);
  const double scale = 2.0 / (solver.problem().density * u_mean * u_mean * kDiameter);
  const auto front = evaluate_at(solver.space(), solver.solution(), {0.15, 0.2});
  const auto back = evaluate_at(solver.space(), solver.solution(), {0.25, 0.2});
  return {scale * f.residual.x(), scale * f.residual.y(), scale * f.boundary_integral().x(),
          scale * f.boundary_integral().y(), front->pressure - back->pressure};
}

/// Maximum of a sampled series refined by the parabola through the largest sample and its neighbours.
struct Peak { double time, value; };
Peak parabolic_peak(const std::vector<double>& t, const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return {t[i], y[i]};
  const double y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
  const double denom = y0 - 2 * y1 + y2;
  if (denom >= 0) return {t[i], y1};
  const double s = 0.5 * (y0 - y2) / denom;  // offset in steps (uniform dt near the peak)
  const double dt = 0.5 * (t[i + 1] - t[i - 1]);
  return {t[i] + s * dt, y1 - 0.25 * (y0 - y2) * s};
}

}  // namespace

BenchmarkResult run_dfg_2d1(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 2, 0, 4, "dfg-2d1");
  const auto start = Clock::now();
  const double u_max = 0.3, u_mean = 2 * u_max / 3;
  BenchmarkOptions steady = options;
  steady.linearization = Linearization::Newton;  // a steady solve
  DfgSetup dfg = make_dfg(level, [u_max](double) { return u_max; }, steady);
  BenchmarkResult result = bench_support::make_result("dfg-2d1", level);
  result.seconds.mesh = dfg.mesh_seconds;
  const StepReport step = dfg.solver.solve_steady();
  add_step(result, step);
  const Coefficients c = coefficients(dfg.solver, u_mean);
  add_quantity(result, "cd", c.cd, 5.57953523384);
  add_quantity(result, "cl", c.cl, 0.010618948146);
  add_quantity(result, "dp", c.dp, 0.11752016697);
  add_quantity(result, "cd_boundary_integral", c.cd_boundary, 5.57953523384);
  add_quantity(result, "cl_boundary_integral", c.cl_boundary, 0.010618948146);
  result.dofs = dfg.solver.space().dof_count();
  char note[200];
  std::snprintf(note, sizeof note, "%d triangles, %d curved; Newton residuals:", dfg.solver.space().triangle_count(),
                [&] { int n = 0; for (int t = 0; t < dfg.solver.space().triangle_count(); ++t) n += dfg.solver.space().is_curved(t); return n; }());
  std::string residuals = note;
  for (double r : step.residual_norms) {
    std::snprintf(note, sizeof note, " %.2e", r);
    residuals += note;
  }
  result.notes.push_back(residuals);
  // Why the boundary-integral lift is far off at coarse levels: the lift is 525× smaller than the drag, and the
  // boundary integral's force error (the P1 pressure and P2 gradient on the cylinder's edges) is of the drag's
  // size in absolute terms, so it is a large fraction of the lift; the residual (reaction) values cd, cl are the
  // benchmark's results (docs/fluid.md, "Surface forces").
  std::snprintf(note, sizeof note,
                "boundary integral (for comparison): |c_L error| %.2e = %.1e of c_D (residual: %.2e); |c_D error| %.2e",
                std::abs(c.cl_boundary - 0.010618948146), std::abs(c.cl_boundary - 0.010618948146) / 5.57953523384,
                std::abs(c.cl - 0.010618948146), std::abs(c.cd_boundary - 5.57953523384));
  result.notes.emplace_back(note);
  if (options.observer) options.observer(dfg.solver, {kCylinder});
  result.seconds.total = seconds_since(start);
  return result;
}

namespace {

struct UnsteadyRun {
  std::vector<double> t, cd, cl, dp;
};

// Advances to end_time in steps of dt; run_end_time is the whole run's end (for options.progress).
UnsteadyRun run_unsteady(DfgSetup& dfg, BenchmarkResult& result, const BenchmarkOptions& options,
                         double end_time, double dt, double run_end_time) {
  UnsteadyRun run;
  int steps = 0;
  while (dfg.solver.time() < end_time - 1e-12) {
    try {
      add_step(result, dfg.solver.advance(std::min(dt, end_time - dfg.solver.time())));
    } catch (const FlowBlowUp& e) {  // name the step of this run
      throw FlowBlowUp(result.bench + ": step " + std::to_string(result.time_steps + steps + 1) + ": " + e.what(),
                       e.time(), e.max_speed(), e.speed_limit());
    }
    ++steps;
    const double t = dfg.solver.time();
    if (options.progress) options.progress(t, run_end_time);
    const Coefficients c = coefficients(dfg.solver, 1.0);  // Ū = 1 for 2D-2 and 2D-3 (U_max = 1.5)
    run.t.push_back(t);
    run.cd.push_back(c.cd);
    run.cl.push_back(c.cl);
    run.dp.push_back(c.dp);
    if (options.observer && steps % std::max(1, options.frame_every) == 0) options.observer(dfg.solver, {kCylinder});
  }
  result.time_steps += steps;
  return run;
}

}  // namespace

// 2D-2: U = 1.5 (Ū = 1, Re = 100). From rest: a spin-up with 4Δt up to t_end − 4 s, then Δt (default 0.005) up
// to t_end (default 8 s); the variable-step BDF2 formula takes the change of step. The statistics use the last
// complete lift period: max c_D, max c_L (parabolic refinement) and St = D/(Ū·period) from successive c_L maxima.
BenchmarkResult run_dfg_2d2(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 0, 0, 3, "dfg-2d2");
  const auto start = Clock::now();
  DfgSetup dfg = make_dfg(level, [](double) { return 1.5; }, options);
  BenchmarkResult result = bench_support::make_result("dfg-2d2", level);
  result.seconds.mesh = dfg.mesh_seconds;
  const double end_time = options.end_time > 0 ? options.end_time : 8.0;
  const double dt = options.time_step > 0 ? options.time_step : 0.005;
  const double spin_up_end = std::max(0.0, end_time - 4.0);
  if (spin_up_end > 0) run_unsteady(dfg, result, options, spin_up_end, 4 * dt, end_time);
  const UnsteadyRun run = run_unsteady(dfg, result, options, end_time, dt, end_time);
  // Local maxima of c_L.
  std::vector<Peak> lift_peaks;
  for (std::size_t i = 1; i + 1 < run.cl.size(); ++i) {
    if (run.cl[i] > run.cl[i - 1] && run.cl[i] >= run.cl[i + 1] && run.cl[i] > 0.1) {
      lift_peaks.push_back(parabolic_peak(run.t, run.cl, i));
    }
  }
  if (lift_peaks.size() >= 2) {
    const Peak a = lift_peaks[lift_peaks.size() - 2], b = lift_peaks.back();
    const double period = b.time - a.time;
    double cd_max = -1e300;
    for (std::size_t i = 1; i + 1 < run.t.size(); ++i) {
      if (run.t[i] < a.time || run.t[i] > b.time) continue;
      if (run.cd[i] >= run.cd[i - 1] && run.cd[i] >= run.cd[i + 1]) cd_max = std::max(cd_max, parabolic_peak(run.t, run.cd, i).value);
    }
    add_quantity(result, "cd_max", cd_max, 3.2274);
    add_quantity(result, "cl_max", b.value, 1.0039);
    add_quantity(result, "strouhal", kDiameter / (1.0 * period), 0.3018);
    char note[160];
    std::snprintf(note, sizeof note, "last lift period %.4f s ending at t = %.4f s; %zu lift maxima",
                  period, b.time, lift_peaks.size());
    result.notes.emplace_back(note);
  } else {
    result.notes.emplace_back("no periodic shedding yet: fewer than two lift maxima (run longer with --end-time)");
  }
  result.dofs = dfg.solver.space().dof_count();
  result.seconds.total = seconds_since(start);
  return result;
}

// 2D-3: U(t) = 1.5 sin(πt/8) on t ∈ [0, 8], from rest; Δt = 0.01 (default). Coefficients with Ū = 1 (the
// definition of the benchmark, not the instantaneous mean velocity).
BenchmarkResult run_dfg_2d3(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 0, 0, 3, "dfg-2d3");
  const auto start = Clock::now();
  DfgSetup dfg = make_dfg(level, [](double t) { return 1.5 * std::sin(M_PI * t / 8); }, options);
  BenchmarkResult result = bench_support::make_result("dfg-2d3", level);
  result.seconds.mesh = dfg.mesh_seconds;
  const double end_time = options.end_time > 0 ? options.end_time : 8.0;
  const double dt = options.time_step > 0 ? options.time_step : 0.01;
  const UnsteadyRun run = run_unsteady(dfg, result, options, end_time, dt, end_time);
  std::size_t i_cd = 0, i_cl = 0;
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    if (run.cd[i] > run.cd[i_cd]) i_cd = i;
    if (run.cl[i] > run.cl[i_cl]) i_cl = i;
  }
  const Peak cd = parabolic_peak(run.t, run.cd, i_cd), cl = parabolic_peak(run.t, run.cl, i_cl);
  add_quantity(result, "cd_max", cd.value, 2.950921575);
  add_quantity(result, "cl_max", cl.value, 0.47795);
  add_quantity(result, "t_cd_max", cd.time, 3.93625);
  add_quantity(result, "t_cl_max", cl.time, 5.693125);
  if (end_time >= 8.0 - 1e-12) add_quantity(result, "dp_t8", run.dp.back(), -0.1116);
  result.dofs = dfg.solver.space().dof_count();
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace cosim::fluid
