// poiseuille and hydrostatic: the two cases that P2–P1 reproduces to round-off.
#include <cmath>

#include "benchmark_support.hpp"
#include "cosim/fluid/field_evaluation.hpp"
#include "cosim/fluid/structured_mesh.hpp"

namespace cosim::fluid {

using bench_support::add_quantity;
using bench_support::add_step;
using bench_support::Clock;
using bench_support::seconds_since;

// Channel [0, L] × [0, H], parabolic inflow u = 4 U y (H − y)/H² on the left, no-slip walls, do-nothing outflow
// on the right. Exact: the same parabola everywhere and p = G (L − x), G = 8 μ U / H² (so that p = 0 at the
// outflow, as μ ∂u/∂n − p n = 0 requires).
BenchmarkResult run_poiseuille(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 2, 0, 6, "poiseuille");
  const auto start = Clock::now();
  const double length = 2.0, height = 1.0, u_max = 1.0, rho = 1.0, mu = 0.1;
  const double gradient = 8 * mu * u_max / (height * height);
  const auto exact_u = [&](const Eigen::Vector2d& x) {
    return Eigen::Vector2d(4 * u_max * x.y() * (height - x.y()) / (height * height), 0.0);
  };
  BenchmarkResult result = bench_support::make_result("poiseuille", level);
  const int n = 2 << level;
  TaylorHoodSpace space(structured_rectangle_mesh({0, 0}, {length, height}, 2 * n, n));
  result.seconds.mesh = seconds_since(start);
  NavierStokesProblem problem;
  problem.density = rho;
  problem.viscosity = mu;
  const VelocityDirichlet wall{[](const Eigen::Vector2d&, double) { return Eigen::Vector2d::Zero(); }};
  problem.boundary_conditions = {{1, wall},
                                 {2, TractionFree{}},
                                 {3, wall},
                                 {4, VelocityDirichlet{[&](const Eigen::Vector2d& x, double) { return exact_u(x); }}}};
  NavierStokesSolver solver(std::move(space), problem);
  add_step(result, solver.solve_steady());
  const auto& s = solver.space();
  const auto state = solver.state();
  double max_u_error = 0, max_p_error = 0;
  for (int i = 0; i < s.p2_node_count(); ++i) {
    max_u_error = std::max(max_u_error, (state.velocity[static_cast<std::size_t>(i)] - exact_u(s.p2_nodes()[static_cast<std::size_t>(i)])).norm());
  }
  for (int k = 0; k < s.vertex_count(); ++k) {
    const double exact_p = gradient * (length - s.mesh().nodes[static_cast<std::size_t>(k)].x());
    max_p_error = std::max(max_p_error, std::abs(state.pressure[static_cast<std::size_t>(k)] - exact_p));
  }
  const auto inflow = evaluate_at(s, solver.solution(), {0.0, 0.5 * height});
  const auto outflow = evaluate_at(s, solver.solution(), {length, 0.5 * height});
  add_quantity(result, "max_velocity_error", max_u_error, 0.0);
  add_quantity(result, "max_pressure_error", max_p_error, 0.0);
  add_quantity(result, "pressure_gradient", (outflow->pressure - inflow->pressure) / length, -gradient);
  result.dofs = s.dof_count();
  if (options.observer) options.observer(solver, {});
  result.seconds.total = seconds_since(start);
  return result;
}

namespace {

geometry::Polygon regular_polygon(const Eigen::Vector2d& centre, double radius, int corners, double phase) {
  geometry::Polygon p;
  for (int k = 0; k < corners; ++k) {
    const double a = phase + 2 * M_PI * k / corners;
    p.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

double polygon_area(const geometry::Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

}  // namespace

// Water at rest in the unit box with three polygonal holes, under gravity g = (0, −9.81): u = 0 and
// p = ρ g (y_top − y) + c exactly in P2–P1, and the force on each hole is the buoyancy (0, ρ |g| area).
// The steady solve is followed by five BDF steps, which must keep the fluid at rest.
BenchmarkResult run_hydrostatic(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 1, 0, 4, "hydrostatic");
  const auto start = Clock::now();
  const double rho = 1000, mu = 1, g = 9.81;
  Domain domain;
  domain.outer = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  domain.outer_markers = {1, 1, 1, 1};
  domain.holes = {regular_polygon({0.3, 0.3}, 0.12, 3, 0.3), regular_polygon({0.7, 0.35}, 0.15, 5, 0.1),
                  regular_polygon({0.45, 0.72}, 0.14, 4, 0.5)};
  domain.hole_markers = {10, 11, 12};
  const double h = 0.1 / (1 << level);
  TaylorHoodSpace space(generate_mesh(domain, bench_support::uniform_sizing(h)));
  BenchmarkResult result = bench_support::make_result("hydrostatic", level);
  result.seconds.mesh = seconds_since(start);
  NavierStokesProblem problem;
  problem.density = rho;
  problem.viscosity = mu;
  problem.gravity = {0, -g};
  const RigidBodyMotion at_rest{};
  for (int m : {1, 10, 11, 12}) problem.boundary_conditions[m] = at_rest;
  NavierStokesSolver solver(std::move(space), problem);
  add_step(result, solver.solve_steady());
  for (int step = 0; step < 5; ++step) add_step(result, solver.advance(1e-3));
  result.time_steps = 5;
  double max_u = 0;
  for (const auto& u : solver.state().velocity) max_u = std::max(max_u, u.norm());
  add_quantity(result, "max_velocity", max_u, 0.0);
  for (std::size_t k = 0; k < domain.holes.size(); ++k) {
    const double buoyancy = rho * g * polygon_area(domain.holes[k]);
    const SurfaceForces f = solver.surface_forces(domain.hole_markers[k], Eigen::Vector2d::Zero());
    const std::string hole = "hole" + std::to_string(k);
    add_quantity(result, hole + "_force_y", f.boundary_integral().y(), buoyancy);
    add_quantity(result, hole + "_force_y_residual", f.residual.y(), buoyancy);
    add_quantity(result, hole + "_force_x", f.boundary_integral().x() / buoyancy, 0.0);
  }
  result.dofs = solver.space().dof_count();
  if (options.observer) options.observer(solver, domain.hole_markers);
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace cosim::fluid
