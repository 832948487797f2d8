// NavierStokesSolver: BDF1/BDF2 (variable step) time stepping and steady solves with Newton–Raphson or the
// semi-implicit Oseen step, on the assembly of system_assembly.cpp and UMFPACK (sparse_lu.cpp).
#include "cosim/fluid/navier_stokes_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "constraints.hpp"
#include "cosim/fluid/field_evaluation.hpp"
#include "petsc_system_solver.hpp"
#include "reusing_linear_solver.hpp"
#include "surface_forces_internal.hpp"
#include "system_assembly.hpp"

namespace cosim::fluid {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// BDF coefficients (a0, a1, a2) of du/dt ≈ (a0 u_{n+1} + a1 u_n + a2 u_{n−1})/Δt for step ratio r = Δt/Δt_prev.
struct BdfCoefficients { double a0, a1, a2; };
BdfCoefficients bdf1() { return {1.0, -1.0, 0.0}; }
BdfCoefficients bdf2(double r) { return {(1 + 2 * r) / (1 + r), -(1 + r), r * r / (1 + r)}; }  // eq. (5) at r = 1

double norm_free(const std::vector<double>& r, const std::vector<char>& constrained) {
  double s = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!constrained[i]) s += r[i] * r[i];
  }
  return std::sqrt(s);
}

/// The speed that drives the flow at time t, m/s (docs/fluid.md, "Blow-up check"): the largest Dirichlet
/// boundary speed (x carries the values at t), sqrt(|g| L) and sqrt(max|f|/ρ · L) at the vertices, L the
/// diagonal of the mesh's bounding box: a fluid accelerated by a at most over the whole domain reaches
/// sqrt(2 a L).
double driving_speed(const TaylorHoodSpace& space, const Constraints& constraints, const NavierStokesProblem& problem,
                     const std::vector<double>& x, double t) {
  const auto n2 = static_cast<std::size_t>(space.p2_node_count());
  double speed = 0;
  for (int node : constraints.dirichlet_nodes) {
    const auto i = static_cast<std::size_t>(node);
    speed = std::max(speed, std::hypot(x[i], x[n2 + i]));
  }
  Eigen::Vector2d lo = space.p2_nodes()[0], hi = lo;
  for (int k = 0; k < space.vertex_count(); ++k) {
    lo = lo.cwiseMin(space.p2_nodes()[static_cast<std::size_t>(k)]);
    hi = hi.cwiseMax(space.p2_nodes()[static_cast<std::size_t>(k)]);
  }
  const double length = (hi - lo).norm();
  double acceleration = problem.gravity.norm();  // m/s²
  if (problem.body_force) {
    for (int k = 0; k < space.vertex_count(); ++k)
      acceleration = std::max(acceleration, problem.body_force(space.p2_nodes()[static_cast<std::size_t>(k)], t).norm() / problem.density);
  }
  return std::max(speed, std::sqrt(acceleration * length));
}

double shortest_edge(const TaylorHoodSpace& space) {
  double h = INFINITY;
  for (const auto& tri : space.mesh().triangles)
    for (int e = 0; e < 3; ++e)
      h = std::min(h, (space.p2_nodes()[static_cast<std::size_t>(tri[e])] -
                       space.p2_nodes()[static_cast<std::size_t>(tri[(e + 1) % 3])]).norm());
  return h;
}

double max_nodal_speed(std::span<const Eigen::Vector2d> u) {
  double s = 0;
  for (const auto& v : u) s = std::max(s, v.norm());
  return s;
}

}  // namespace

struct NavierStokesSolver::Impl {
  TaylorHoodSpace space;
  NavierStokesProblem problem;
  SolverOptions options;
  Constraints constraints;
  SystemPattern pattern;
  BoundaryRows boundary;                              // the residual rows the forces read (fixed topology)
  std::unique_ptr<ReusingLinearSolver> linear_solver;
  std::unique_ptr<PetscSystemSolver> distributed_solver;  // instead of linear_solver for the Petsc* kinds
  double factored_time_coefficient = 0;               // a0/Δt of the matrix last factored (reuse policy)
  std::vector<double> values, residual, rhs, delta;
  std::vector<double> x;                              // current state (global dofs)
  std::vector<Eigen::Vector2d> u_n, u_nm1;            // velocity history at the P2 nodes
  int history_length = 0;                             // steps available: 0 (no step yet), 1, 2
  double dt_prev = 0;
  double t = 0;
  std::vector<double> last_residual;                  // full residual of the last solve (forces)
  std::vector<double> last_residual_true_stress;      // the same in the true-stress form (torques)
  double largest_driving_speed = 0;                   // running max of driving_speed() over the steps, m/s
  double initial_speed = 0;                           // max |u| of the last set_state / restore_history, m/s

  Impl(TaylorHoodSpace s, NavierStokesProblem p, SolverOptions o)
      : space(std::move(s)), problem(std::move(p)), options(o) {
    constraints = make_constraints(space, problem.boundary_conditions);
    pattern = build_system_pattern(space, constraints.constrained);
    boundary = boundary_rows(space, pattern.blocks);
    linear_solver = std::make_unique<ReusingLinearSolver>(pattern.size, pattern.col_start, pattern.row_index, options.reuse);
    if (options.linear_solver != LinearSolverKind::Umfpack)
      distributed_solver = std::make_unique<PetscSystemSolver>(pattern.size, pattern.col_start, pattern.row_index,
                                                               2 * space.p2_node_count(), options.linear_solver,
                                                               options.iterative_relative_tolerance);
    x.assign(static_cast<std::size_t>(space.dof_count()), 0.0);
    apply_dirichlet_values(space, constraints, problem.boundary_conditions, t, x);
  }

  std::vector<Eigen::Vector2d> nodal_velocity() const {
    const int n2 = space.p2_node_count();
    std::vector<Eigen::Vector2d> u(static_cast<std::size_t>(n2));
    for (int i = 0; i < n2; ++i) u[static_cast<std::size_t>(i)] = {x[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(n2 + i)]};
    return u;
  }

  void shift_pressure_to_zero_mean() {
    if (constraints.pinned_pressure_dof < 0) return;
    const double mean = pressure_integral(space, x) / domain_area(space);
    for (int k = 0; k < space.vertex_count(); ++k) x[static_cast<std::size_t>(space.p_dof(k))] -= mean;
  }

  /// Newton (or a single Oseen solve if `single_linear_solve`) for the system described by `input` (its
  /// solution span is bound to x). Dirichlet values at time `t_solve` are imposed first.
  StepReport solve_nonlinear(AssemblyInput input, double t_solve, bool single_linear_solve) {
    const auto start = Clock::now();
    StepReport report;
    apply_dirichlet_values(space, constraints, problem.boundary_conditions, t_solve, x);
    input.solution = x;
    const int max_iterations = single_linear_solve ? 1 : options.max_newton_iterations;
    double r0 = -1;
    bool final_residual_known = false;  // `residual` holds the residual at the final state (no pass needed)
    for (int it = 0;; ++it) {
      auto t0 = Clock::now();
      if (single_linear_solve && it == 1) {
        // One Oseen solve: the residual after it is that of the final state, assembled below for the forces.
        report.converged = true;
        break;
      }
      const bool may_solve = it < max_iterations;
      // Newton, after a solve: the residual alone decides whether another solve (and Jacobian) is needed. Before
      // the first solve the Jacobian pass below gives the residual too (Newton never stops at it = 0 unless
      // R = 0), and so does the single Oseen solve.
      if (!single_linear_solve && it > 0) {
        assemble_system(space, pattern, input, residual, nullptr);
        const double r = norm_free(residual, constraints.constrained);
        report.residual_norms.push_back(r);
        const bool converged = r <= options.absolute_tolerance || r <= options.relative_tolerance * r0;
        if (converged || !may_solve) {
          report.converged = converged;
          report.seconds.assemble += seconds_since(t0);
          final_residual_known = true;
          break;
        }
      }
      assemble_system(space, pattern, input, residual, &values);
      if (single_linear_solve || it == 0) {
        const double r = norm_free(residual, constraints.constrained);
        report.residual_norms.push_back(r);
        if (r0 < 0) r0 = r;
        if (!single_linear_solve && r == 0) {  // the initial guess solves the step exactly
          report.converged = true;
          report.seconds.assemble += seconds_since(t0);
          final_residual_known = true;
          break;
        }
      }
      report.seconds.assemble += seconds_since(t0);
      rhs.assign(residual.size(), 0.0);
      for (std::size_t i = 0; i < residual.size(); ++i) rhs[i] = constraints.constrained[i] ? 0.0 : -residual[i];
      // The mass term a0/Δt dominates the matrix at small Δt: a change of it needs a fresh factorization.
      const double a = input.coefficients.time_coefficient;
      if (std::abs(a - factored_time_coefficient) > options.reuse.max_time_coefficient_change * std::abs(a))
        linear_solver->invalidate();
      delta.assign(residual.size(), 0.0);
      const LinearSolveReport linear = distributed_solver ? distributed_solver->solve(values, rhs, delta)
                                                          : linear_solver->solve(values, rhs, delta);
      if (linear.factored) {
        factored_time_coefficient = a;
        ++report.factorizations;
      }
      report.krylov_iterations += linear.krylov_iterations;
      report.seconds.factor += linear.factor_seconds;
      report.seconds.solve += linear.solve_seconds;
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += delta[i];
      ++report.newton_iterations;
    }
    // The pressure shift changes the state (not the residual's sums over a closed hole, c ∮ n = 0, but its
    // entries): the residual assembled before it is then not the final one.
    if (constraints.pinned_pressure_dof >= 0) final_residual_known = false;
    shift_pressure_to_zero_mean();
    // The residuals at the final state for the residual-based forces: the solve's own form for the force, the
    // true-stress form for the torque (surface_forces_internal.hpp explains why). Newton's converged residual
    // pass is the first of them already.
    const auto t_forces = Clock::now();
    // Only their boundary rows are read (surface_forces_internal.hpp): without Newton's converged residual pass,
    // both come from the boundary triangles alone (equal on those rows to a full pass, 0 elsewhere).
    if (final_residual_known) {
      last_residual.swap(residual);
    } else {
      assemble_boundary_residual(space, boundary, input, last_residual);
      if (single_linear_solve) report.residual_norms.push_back(linear_residual_norm());
    }
    if (input.coefficients.true_stress) {
      last_residual_true_stress = last_residual;  // the solve's own form is the true-stress one
    } else {
      input.coefficients.true_stress = true;
      assemble_boundary_residual(space, boundary, input, last_residual_true_stress);
    }
    report.seconds.assemble += seconds_since(t_forces);
    report.seconds.total = seconds_since(start);
    return report;
  }

  /// ‖A δ − rhs‖₂ on the free rows for the last linear solve (`values`, `delta`, `rhs`): the residual of the Oseen
  /// system after its solve, which is affine in the state (R(x + δ) = R(x) + A δ, rhs = −R(x) on free rows).
  double linear_residual_norm() const {
    std::vector<double> r(rhs.size(), 0.0);
    for (int j = 0; j < pattern.size; ++j) {
      const double dj = delta[static_cast<std::size_t>(j)];
      for (auto k = pattern.col_start[static_cast<std::size_t>(j)]; k < pattern.col_start[static_cast<std::size_t>(j) + 1]; ++k)
        r[static_cast<std::size_t>(pattern.row_index[static_cast<std::size_t>(k)])] += values[static_cast<std::size_t>(k)] * dj;
    }
    for (std::size_t i = 0; i < r.size(); ++i) r[i] -= rhs[i];
    return norm_free(r, constraints.constrained);
  }

  /// The blow-up check of a step to t_new (x holds the new state; `before_solve`: x holds the step's start, whose
  /// non-finite values would reach the matrix): throws FlowBlowUp for a non-finite dof or a speed above
  /// blow_up_speed_factor · U_ref.
  void check_for_blow_up(double t_new, double dt, bool before_solve = false) {
    const auto n2 = static_cast<std::size_t>(space.p2_node_count());
    bool finite = true;
    for (double v : x) finite = finite && std::isfinite(v);
    for (const auto& u : u_n) finite = finite && u.allFinite();
    if (before_solve && finite) return;
    largest_driving_speed = std::max(largest_driving_speed, driving_speed(space, constraints, problem, x, t_new));
    const double reference = largest_driving_speed > 0 ? largest_driving_speed : initial_speed;  // U_ref, m/s
    const double limit = options.blow_up_speed_factor * reference;
    std::size_t fastest = 0;
    double max_speed = 0;
    for (std::size_t i = 0; finite && i < n2; ++i) {
      const double s = std::hypot(x[i], x[n2 + i]);
      if (s > max_speed) max_speed = s, fastest = i;
    }
    if (finite && (options.blow_up_speed_factor <= 0 || max_speed <= limit)) return;
    const double h = shortest_edge(space);
    char what[512];
    if (!finite) {
      std::snprintf(what, sizeof what, "NavierStokesSolver::advance: flow blow-up at t = %.6g s (dt = %.3g s): non-finite "
                    "velocity or pressure %s; try a smaller time step (dt <= h_min/U_ref = %.3g s, h_min = %.3g m, "
                    "U_ref = %.3g m/s)", t_new, dt, before_solve ? "at the start of the step" : "after the solve",
                    h / reference, h, reference);
    } else {
      const Eigen::Vector2d& at = space.p2_nodes()[fastest];
      std::snprintf(what, sizeof what, "NavierStokesSolver::advance: flow blow-up at t = %.6g s (dt = %.3g s): |u| = %.3g m/s "
                    "at (%.4g, %.4g) m exceeds %g x U_ref = %.3g m/s (U_ref: the largest boundary speed, sqrt(|g| L), "
                    "sqrt(|f|/rho L)); convective CFL U_ref dt/h_min = %.3g: try dt <= h_min/U_ref = %.3g s",
                    t_new, dt, max_speed, at.x(), at.y(), options.blow_up_speed_factor, limit, reference * dt / h,
                    h / reference);
    }
    throw FlowBlowUp(what, t_new, finite ? max_speed : NAN, limit);
  }
};

NavierStokesSolver::NavierStokesSolver(TaylorHoodSpace space, NavierStokesProblem problem, SolverOptions options)
    : impl_(std::make_unique<Impl>(std::move(space), std::move(problem), options)) {}
NavierStokesSolver::~NavierStokesSolver() = default;
NavierStokesSolver::NavierStokesSolver(NavierStokesSolver&&) noexcept = default;
NavierStokesSolver& NavierStokesSolver::operator=(NavierStokesSolver&&) noexcept = default;

StepReport NavierStokesSolver::solve_steady() {
  Impl& m = *impl_;
  AssemblyInput input;
  input.coefficients = {m.problem.density, m.problem.viscosity, 0.0, true, m.problem.gravity,
                        &m.problem.body_force, m.t};
  input.coefficients.true_stress = m.problem.viscous_form == ViscousForm::TrueStress;
  StepReport report = m.solve_nonlinear(input, m.t, false);
  if (!report.converged) {
    throw std::runtime_error("NavierStokesSolver::solve_steady: Newton did not converge in " +
                             std::to_string(m.options.max_newton_iterations) + " iterations (last residual " +
                             std::to_string(report.residual_norms.back()) + ")");
  }
  return report;
}

StepReport NavierStokesSolver::advance(double dt, const MeshVelocity* mesh_velocity) {
  Impl& m = *impl_;
  if (!(dt > 0)) throw std::invalid_argument("NavierStokesSolver::advance: dt must be > 0, got " + std::to_string(dt));
  if (mesh_velocity != nullptr && static_cast<int>(mesh_velocity->size()) != m.space.p2_node_count()) {
    throw std::invalid_argument("NavierStokesSolver::advance: mesh velocity has " +
                                std::to_string(mesh_velocity->size()) + " entries, expected " +
                                std::to_string(m.space.p2_node_count()) + " (one per P2 node)");
  }
  const std::vector<Eigen::Vector2d> u_now = m.nodal_velocity();
  if (m.history_length == 0) {
    m.u_n = u_now;
    m.history_length = 1;
  }
  const bool second_order = m.history_length >= 2;
  const double r = second_order ? dt / m.dt_prev : 0.0;
  const BdfCoefficients c = second_order ? bdf2(r) : bdf1();
  // History term h = (a1 u_n + a2 u_{n−1})/Δt and the extrapolated velocity u* = (1 + r) u_n − r u_{n−1}.
  std::vector<Eigen::Vector2d> history(m.u_n.size()), extrapolated(m.u_n.size());
  for (std::size_t i = 0; i < m.u_n.size(); ++i) {
    const Eigen::Vector2d older = second_order ? m.u_nm1[i] : Eigen::Vector2d::Zero();
    history[i] = (c.a1 * m.u_n[i] + c.a2 * older) / dt;
    extrapolated[i] = second_order ? Eigen::Vector2d((1 + r) * m.u_n[i] - r * m.u_nm1[i]) : m.u_n[i];
  }
  // Initial guess: the extrapolated velocity (Newton converges in fewer iterations).
  const int n2 = m.space.p2_node_count();
  for (int i = 0; i < n2; ++i) {
    m.x[static_cast<std::size_t>(i)] = extrapolated[static_cast<std::size_t>(i)].x();
    m.x[static_cast<std::size_t>(n2 + i)] = extrapolated[static_cast<std::size_t>(i)].y();
  }
  const double t_new = m.t + dt;
  m.check_for_blow_up(t_new, dt, /*before_solve=*/true);  // a non-finite start (set_state) would reach UMFPACK
  const bool semi_implicit = m.options.linearization == Linearization::SemiImplicit;
  AssemblyInput input;
  input.convecting = semi_implicit ? &extrapolated : nullptr;
  input.mesh_velocity = mesh_velocity;
  input.history = &history;
  input.coefficients = {m.problem.density, m.problem.viscosity, c.a0 / dt, !semi_implicit, m.problem.gravity,
                        &m.problem.body_force, t_new};
  input.coefficients.true_stress = m.problem.viscous_form == ViscousForm::TrueStress;
  StepReport report = m.solve_nonlinear(input, t_new, semi_implicit);
  if (!report.converged) {
    throw std::runtime_error("NavierStokesSolver::advance: Newton did not converge in " +
                             std::to_string(m.options.max_newton_iterations) + " iterations at t = " +
                             std::to_string(t_new) + " (last residual " +
                             std::to_string(report.residual_norms.back()) + ")");
  }
  m.check_for_blow_up(t_new, dt);
  m.u_nm1 = std::move(m.u_n);
  m.u_n = m.nodal_velocity();
  m.history_length = 2;
  m.dt_prev = dt;
  m.t = t_new;
  return report;
}

void NavierStokesSolver::set_state(const FlowState& state) {
  Impl& m = *impl_;
  if (static_cast<int>(state.velocity.size()) != m.space.p2_node_count() ||
      static_cast<int>(state.pressure.size()) != m.space.vertex_count()) {
    throw std::invalid_argument("NavierStokesSolver::set_state: expected " + std::to_string(m.space.p2_node_count()) +
                                " velocities and " + std::to_string(m.space.vertex_count()) + " pressures, got " +
                                std::to_string(state.velocity.size()) + " and " + std::to_string(state.pressure.size()));
  }
  const int n2 = m.space.p2_node_count();
  for (int i = 0; i < n2; ++i) {
    m.x[static_cast<std::size_t>(i)] = state.velocity[static_cast<std::size_t>(i)].x();
    m.x[static_cast<std::size_t>(n2 + i)] = state.velocity[static_cast<std::size_t>(i)].y();
  }
  for (int k = 0; k < m.space.vertex_count(); ++k) m.x[static_cast<std::size_t>(m.space.p_dof(k))] = state.pressure[static_cast<std::size_t>(k)];
  m.history_length = 0;
  m.initial_speed = max_nodal_speed(state.velocity);
  m.last_residual.clear();
  m.last_residual_true_stress.clear();
}

void NavierStokesSolver::set_mesh_nodes(std::span<const Eigen::Vector2d> p2_positions) {
  impl_->space.set_p2_nodes(p2_positions);
  impl_->last_residual.clear();
  impl_->last_residual_true_stress.clear();
}

void NavierStokesSolver::set_boundary_condition(int marker, const BoundaryCondition& bc) {
  Impl& m = *impl_;
  const auto it = m.problem.boundary_conditions.find(marker);
  if (it == m.problem.boundary_conditions.end()) {
    throw std::invalid_argument("NavierStokesSolver::set_boundary_condition: marker " + std::to_string(marker) +
                                " has no condition to replace");
  }
  if (is_dirichlet(it->second) != is_dirichlet(bc)) {
    throw std::invalid_argument("NavierStokesSolver::set_boundary_condition: marker " + std::to_string(marker) +
                                " cannot change between Dirichlet and traction-free (the sparsity pattern is fixed)");
  }
  it->second = bc;
}

void NavierStokesSolver::set_time(double t) { impl_->t = t; }
double NavierStokesSolver::time() const { return impl_->t; }
const TaylorHoodSpace& NavierStokesSolver::space() const { return impl_->space; }
const NavierStokesProblem& NavierStokesSolver::problem() const { return impl_->problem; }
std::span<const double> NavierStokesSolver::solution() const { return impl_->x; }

FlowState NavierStokesSolver::state() const {
  const Impl& m = *impl_;
  FlowState s;
  s.velocity = m.nodal_velocity();
  s.pressure.resize(static_cast<std::size_t>(m.space.vertex_count()));
  for (int k = 0; k < m.space.vertex_count(); ++k) s.pressure[static_cast<std::size_t>(k)] = m.x[static_cast<std::size_t>(m.space.p_dof(k))];
  return s;
}

SolverHistory NavierStokesSolver::history() const {
  const Impl& m = *impl_;
  SolverHistory h;
  h.solution = m.x;
  h.u_n = m.u_n;
  h.u_nm1 = m.u_nm1;
  h.steps = m.history_length;
  h.dt_previous = m.dt_prev;
  h.time = m.t;
  h.last_residual = m.last_residual;
  h.last_residual_true_stress = m.last_residual_true_stress;
  auto reuse = m.linear_solver->reuse_state();
  h.factored_values = std::move(reuse.factored_values);
  h.factorization_stale = reuse.stale;
  h.factored_time_coefficient = m.factored_time_coefficient;
  return h;
}

void NavierStokesSolver::restore_history(const SolverHistory& h) {
  Impl& m = *impl_;
  const auto dofs = static_cast<std::size_t>(m.space.dof_count());
  const auto p2 = static_cast<std::size_t>(m.space.p2_node_count());
  auto expect = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("NavierStokesSolver::restore_history: " + what);
  };
  expect(h.solution.size() == dofs, std::to_string(h.solution.size()) + " dofs, the space has " + std::to_string(dofs));
  expect(h.steps >= 0 && h.steps <= 2, "history length " + std::to_string(h.steps) + " (0, 1 or 2)");
  expect(h.steps < 1 || h.u_n.size() == p2, "u_n has " + std::to_string(h.u_n.size()) + " of " + std::to_string(p2) + " P2 nodes");
  expect(h.steps < 2 || h.u_nm1.size() == p2, "u_{n-1} has " + std::to_string(h.u_nm1.size()) + " of " + std::to_string(p2) + " P2 nodes");
  expect(h.steps < 2 || h.dt_previous > 0, "previous step " + std::to_string(h.dt_previous) + " s (> 0 with a BDF2 history)");
  expect(h.last_residual.empty() || h.last_residual.size() == dofs, "last residual size");
  expect(h.last_residual_true_stress.size() == h.last_residual.size(), "true-stress residual size");
  // The factorization last: it may throw (size) before anything changed, and it is the costly part.
  m.linear_solver->restore_reuse_state({h.factored_values, h.factorization_stale});
  m.factored_time_coefficient = h.factored_time_coefficient;
  m.x = h.solution;
  m.u_n = h.u_n;
  m.u_nm1 = h.u_nm1;
  m.history_length = h.steps;
  m.dt_prev = h.dt_previous;
  m.t = h.time;
  m.last_residual = h.last_residual;
  m.last_residual_true_stress = h.last_residual_true_stress;
  m.initial_speed = max_nodal_speed(m.nodal_velocity());
}

SurfaceForces NavierStokesSolver::surface_forces(int marker, const Eigen::Vector2d& about) const {
  return surface_forces(std::span<const int>(&marker, 1), about);
}

SurfaceForces NavierStokesSolver::surface_forces(std::span<const int> markers, const Eigen::Vector2d& about) const {
  const Impl& m = *impl_;
  SurfaceForces f = boundary_integral_forces(m.space, m.x, m.problem.viscosity, markers, about);
  if (!m.last_residual.empty())
    residual_forces(m.space, m.last_residual, m.last_residual_true_stress, markers, about, f);
  return f;
}

}  // namespace cosim::fluid
