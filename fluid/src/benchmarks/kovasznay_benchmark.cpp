// Kovasznay flow (Re = 40): exact steady Navier–Stokes solution; measured convergence orders.
#include <cmath>
#include <cstdio>

#include "benchmark_support.hpp"
#include "cosim/fluid/field_evaluation.hpp"
#include "cosim/fluid/structured_mesh.hpp"

namespace cosim::fluid {

using bench_support::add_quantity;
using bench_support::add_step;
using bench_support::Clock;
using bench_support::seconds_since;

namespace {

struct Kovasznay {
  double re = 40;
  double lambda = re / 2 - std::sqrt(re * re / 4 + 4 * M_PI * M_PI);
  Eigen::Vector2d velocity(const Eigen::Vector2d& x) const {
    const double e = std::exp(lambda * x.x());
    return {1 - e * std::cos(2 * M_PI * x.y()), lambda / (2 * M_PI) * e * std::sin(2 * M_PI * x.y())};
  }
  Eigen::Matrix2d gradient(const Eigen::Vector2d& x) const {
    const double e = std::exp(lambda * x.x()), c = std::cos(2 * M_PI * x.y()), s = std::sin(2 * M_PI * x.y());
    Eigen::Matrix2d g;
    g << -lambda * e * c, 2 * M_PI * e * s, lambda * lambda / (2 * M_PI) * e * s, lambda * e * c;
    return g;
  }
  double pressure(const Eigen::Vector2d& x) const { return 0.5 * (1 - std::exp(2 * lambda * x.x())); }
};

}  // namespace

// Domain [−0.5, 1] × [−0.5, 1.5], ρ = 1, μ = 1/40, exact velocity on the whole boundary (pressure: zero mean).
// Levels L−2, L−1, L use 3·2^l × 4·2^l cells (h halves exactly); the orders are log2 of successive error
// ratios, expected 3 (velocity L2), 2 (velocity H1), 2 (pressure L2) for P2–P1.
BenchmarkResult run_kovasznay(const BenchmarkOptions& options) {
  const int level = bench_support::level_or(options, 3, 2, 7, "kovasznay");
  const auto start = Clock::now();
  const Kovasznay k;
  BenchmarkResult result = bench_support::make_result("kovasznay", level);
  ExactSolution exact{[&](const Eigen::Vector2d& x) { return k.velocity(x); },
                      [&](const Eigen::Vector2d& x) { return k.gradient(x); },
                      [&](const Eigen::Vector2d& x) { return k.pressure(x); }};
  std::vector<ErrorNorms> errors;
  for (int l = level - 2; l <= level; ++l) {
    const auto t_mesh = Clock::now();
    TaylorHoodSpace space(structured_rectangle_mesh({-0.5, -0.5}, {1.0, 1.5}, 3 << l, 4 << l));
    result.seconds.mesh += seconds_since(t_mesh);
    NavierStokesProblem problem;
    problem.density = 1;
    problem.viscosity = 1.0 / k.re;
    const VelocityDirichlet exact_bc{[&](const Eigen::Vector2d& x, double) { return k.velocity(x); }};
    for (int m : {1, 2, 3, 4}) problem.boundary_conditions[m] = exact_bc;
    NavierStokesSolver solver(std::move(space), problem);
    const StepReport step = solver.solve_steady();
    if (l == level) {
      add_step(result, step);
      result.dofs = solver.space().dof_count();
      if (options.observer) options.observer(solver, {});
    }
    errors.push_back(error_norms(solver.space(), solver.solution(), exact));
    char note[160];
    std::snprintf(note, sizeof note, "level %d: %d dofs, |u-uh|_L2 %.3e, |grad(u-uh)|_L2 %.3e, |p-ph|_L2 %.3e, %d Newton",
                  l, solver.space().dof_count(), errors.back().velocity_l2, errors.back().velocity_h1_semi,
                  errors.back().pressure_l2, step.newton_iterations);
    result.notes.emplace_back(note);
  }
  const auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  add_quantity(result, "order_velocity_l2", order(errors[1].velocity_l2, errors[2].velocity_l2), 3.0);
  add_quantity(result, "order_velocity_h1", order(errors[1].velocity_h1_semi, errors[2].velocity_h1_semi), 2.0);
  add_quantity(result, "order_pressure_l2", order(errors[1].pressure_l2, errors[2].pressure_l2), 2.0);
  add_quantity(result, "order_velocity_l2_coarse", order(errors[0].velocity_l2, errors[1].velocity_l2), 3.0);
  add_quantity(result, "order_velocity_h1_coarse", order(errors[0].velocity_h1_semi, errors[1].velocity_h1_semi), 2.0);
  add_quantity(result, "order_pressure_l2_coarse", order(errors[0].pressure_l2, errors[1].pressure_l2), 2.0);
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace cosim::fluid
