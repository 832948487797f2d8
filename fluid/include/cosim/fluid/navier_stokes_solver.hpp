// The time stepper and steady solver for a NavierStokesProblem on a TaylorHoodSpace (paper Sec. 3, eq. (5)).
//
// Each step solves the fully coupled system for (u_{n+1}, p_{n+1}) with the pressure as Lagrange multiplier:
//   ρ M (a0 u_{n+1} + a1 u_n + a2 u_{n−1})/Δt + K u + N(u − w) u − C p = f,    Cᵀ u = 0,
// with BDF2 coefficients (a0, a1, a2) = ((1+2r)/(1+r), −(1+r), r²/(1+r)), r = Δt_{n+1}/Δt_n (variable step;
// r = 1 gives eq. (5): 3/2, −2, 1/2), and BDF1 (1, −1, 0) on the first step. The nonlinear system is solved by
// Newton–Raphson with the full convective Jacobian, or — `Linearization::SemiImplicit` — by one linear (Oseen)
// solve per step with the convecting velocity extrapolated to t_{n+1}: (1 + r) u_n − r u_{n−1}.
// Linear systems: UMFPACK; the symbolic factorization is computed once per sparsity pattern and kept (ALE moves
// and time steps redo only the numeric factorization).
//
// Pressure level: if no boundary is TractionFree the pressure is defined up to a constant; the solver pins the
// pressure at mesh node 0 during the solve and then shifts p to zero mean over Ω.
#pragma once

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/navier_stokes.hpp"
#include "cosim/fluid/surface_forces.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

/// Mesh velocity w at every P2 node (m/s), for ALE steps on a moving mesh.
using MeshVelocity = std::vector<Eigen::Vector2d>;

enum class Linearization {
  Newton,        ///< full Jacobian of the convection term, iterate to tolerance
  SemiImplicit,  ///< one Oseen solve per step, convecting velocity extrapolated (time-dependent runs only)
};

/// Reuse of a factorization across solves (fluid/src/reusing_linear_solver.hpp): GMRES preconditioned by the last
/// UMFPACK factorization while it converges within `refactor_after` iterations. Off: every solve factors.
struct FactorizationReuse {
  bool enabled = false;
  int max_iterations = 12;   ///< GMRES iterations before giving up and factoring (the solve is then redone)
  int refactor_after = 6;    ///< a Krylov solve that needed more iterations marks the factorization stale
  /// GMRES's own stop, on the preconditioned residual ‖A_old⁻¹(b − A x)‖ / ‖A_old⁻¹b‖. Near A_old,
  /// A_old⁻¹A = I + E with ‖E‖ ≪ 1, so this is the relative error of the solved correction δ to within a factor
  /// 1 ± ‖E‖. δ is the step's departure from its predictor (extrapolated u, p_n), itself of the order of the
  /// time-discretization error per step, so 1e-8 puts the solve error 8 orders below the time error and at
  /// 1e-8 of the correction (docs/fluid.md, "GMRES tolerance").
  double tolerance = 1e-8;
  /// Acceptance on the true relative residual ‖b − A x‖₂/‖b‖₂ (else: factor and solve directly): a safety net
  /// against a stagnating GMRES, 100× the stop (the true and preconditioned residuals differ by the
  /// conditioning of A_old; a fresh factorization reaches 1e-11–1e-10 on the wide-system matrices).
  double max_relative_residual = 1e-6;
  /// A relative change of the mass coefficient a0/Δt larger than this since the factorization forces a new one
  /// (the mass term dominates the matrix at small Δt).
  double max_time_coefficient_change = 0.01;
};

/// Who solves the linear systems (each Newton iteration's, or the one Oseen solve of a step).
enum class LinearSolverKind {
  Umfpack,          ///< serial sparse LU (SuiteSparse), with `reuse` (the default)
  PetscMumps,       ///< parallel LU over the MPI ranks (MUMPS through PETSc): UMFPACK's answer to round-off
  PetscFieldSplit,  ///< FGMRES + Schur-complement field split with BoomerAMG (fluid/src/petsc_system_solver.hpp)
};

struct SolverOptions {
  Linearization linearization = Linearization::Newton;
  FactorizationReuse reuse;
  /// The Petsc* kinds need a build with PETSc (built_with_petsc(), distributed_linear_algebra.hpp) and a live
  /// DistributedSession; every MPI rank then runs the same solver on the same inputs (replicated model).
  LinearSolverKind linear_solver = LinearSolverKind::Umfpack;
  /// PetscFieldSplit's stop on the true relative residual ‖b − A x‖₂/‖b‖₂ of each linear solve.
  double iterative_relative_tolerance = 1e-10;
  int max_newton_iterations = 20;
  double absolute_tolerance = 1e-10;  ///< on ‖R‖₂ of the free rows (momentum in N/m, continuity in m²/s)
  double relative_tolerance = 1e-12;  ///< on ‖R‖₂ / ‖R₀‖₂
  /// Blow-up check after every time step (docs/fluid.md, "Blow-up check"): a non-finite dof, or a speed above
  /// this multiple of the run's speed scale U_ref, throws FlowBlowUp. 0: only non-finite values are checked.
  double blow_up_speed_factor = 10;
};

/// Thrown by NavierStokesSolver::advance when the new state is not physical: a non-finite dof, or a speed
/// max|u| > blow_up_speed_factor · U_ref, with U_ref the largest of the boundary speeds, sqrt(|g| L) and
/// sqrt(|f|/ρ L) seen so far (L the diagonal of the mesh's bounding box); for a flow driven by none of them
/// (a decaying initial field), the largest speed of the state given to set_state. The solver's state is that
/// of the failed step: the run is over (keep what was written before).
class FlowBlowUp : public std::runtime_error {
 public:
  FlowBlowUp(const std::string& what, double time, double max_speed, double speed_limit)
      : std::runtime_error(what), time_(time), max_speed_(max_speed), speed_limit_(speed_limit) {}
  double time() const { return time_; }                ///< t_{n+1} of the failed step, s
  double max_speed() const { return max_speed_; }      ///< largest |u| of the failed state, m/s (NaN if non-finite)
  double speed_limit() const { return speed_limit_; }  ///< blow_up_speed_factor · U_ref, m/s
 private:
  double time_, max_speed_, speed_limit_;
};

/// Wall-clock seconds spent in the phases of one solve (a steady solve or one time step).
struct PhaseSeconds {
  double assemble = 0;
  double factor = 0;  ///< UMFPACK symbolic (first time only) + numeric
  double solve = 0;   ///< triangular solves (and Krylov iterations when a factorization is reused)
  double total = 0;
};

struct StepReport {
  int newton_iterations = 0;             ///< linear solves done
  int factorizations = 0;                ///< numeric factorizations among them (the others: Krylov solves)
  int krylov_iterations = 0;             ///< GMRES iterations, summed over the linear solves
  std::vector<double> residual_norms;    ///< ‖R‖₂ before each iteration, and after the last
  bool converged = false;
  PhaseSeconds seconds;
};

/// Nodal fields: velocity at the P2 nodes (m/s), pressure at the mesh nodes (Pa).
struct FlowState {
  std::vector<Eigen::Vector2d> velocity;
  std::vector<double> pressure;
};

/// Everything a next step of a NavierStokesSolver depends on besides its space, problem and options: for
/// snapshots and checkpoints (fluid/include/cosim/fluid/pore_flow_state.hpp). Restored on a solver with the same
/// space, boundary conditions and options, the next steps repeat the original ones to the bit, also with
/// FactorizationReuse on (the reused factorization is part of it: `factored_values`).
struct SolverHistory {
  std::vector<double> solution;             ///< global dofs, TaylorHoodSpace numbering (u, v at P2 nodes, p), SI
  std::vector<Eigen::Vector2d> u_n, u_nm1;  ///< velocity at t_n and t_{n−1} at the P2 nodes, m/s
  int steps = 0;                            ///< BDF history length: 0 (next step BDF1, u_n taken from solution), 1, 2
  double dt_previous = 0;                   ///< t_n − t_{n−1}, s (variable-step BDF2)
  double time = 0;                          ///< t_n, s
  /// Of the last solve (residual-based forces): the residual at the final state in the solve's form and in the
  /// true-stress form. Exact on the boundary rows (the P2 nodes of every boundary marker, the pressure at boundary
  /// vertices), the only ones the forces read; the other rows are 0, except Newton's `last_residual` (its
  /// converged residual pass, full).
  std::vector<double> last_residual, last_residual_true_stress;
  /// The linear solver's reuse state (FactorizationReuse; reusing_linear_solver.hpp): the matrix values the
  /// current factorization was made from, in the system pattern's layout (empty when it is stale or there is
  /// none: the next solve factors afresh), whether it is stale, and the mass coefficient a0/Δt of that matrix
  /// (1/s). A restore refactors those values, so the next Krylov solves reuse the same factorization: restored
  /// runs repeat the original steps to the bit with reuse on too.
  std::vector<double> factored_values;
  bool factorization_stale = true;
  double factored_time_coefficient = 0;
};

class NavierStokesSolver {
 public:
  /// Throws std::invalid_argument if a boundary marker of the mesh has no condition, or a condition names a
  /// marker the mesh lacks. The space is copied (the solver owns its geometry; ALE moves go through
  /// `set_mesh_nodes`). Initial state: fluid at rest with p = 0, t = 0.
  NavierStokesSolver(TaylorHoodSpace space, NavierStokesProblem problem, SolverOptions options = {});
  ~NavierStokesSolver();
  NavierStokesSolver(NavierStokesSolver&&) noexcept;
  NavierStokesSolver& operator=(NavierStokesSolver&&) noexcept;

  /// Steady solve at the current time (Newton, always). Starts from the current state.
  StepReport solve_steady();
  /// One step t → t + dt. `mesh_velocity` (P2 nodes; nullptr: fixed mesh) enters the convection as (u − w)·∇u;
  /// the step is taken on the current node positions (call `set_mesh_nodes` first for an ALE move).
  /// Throws std::invalid_argument if dt <= 0 or w has the wrong size; std::runtime_error if Newton fails;
  /// FlowBlowUp if the new state is non-finite or far faster than anything drives it (SolverOptions).
  StepReport advance(double dt, const MeshVelocity* mesh_velocity = nullptr);

  /// Replaces the state (initial condition, or a field transferred after re-meshing). Forgets the BDF history:
  /// the next step is BDF1.
  void set_state(const FlowState& state);
  /// ALE move with unchanged topology: new positions of all P2 nodes (see TaylorHoodSpace::set_p2_nodes).
  void set_mesh_nodes(std::span<const Eigen::Vector2d> p2_positions);
  /// Changes a boundary condition (e.g. a hole's rigid-body velocity each coupling step). The kind of
  /// condition (Dirichlet or not) must stay the same: the sparsity pattern is kept.
  void set_boundary_condition(int marker, const BoundaryCondition& bc);
  void set_time(double t);

  double time() const;
  const TaylorHoodSpace& space() const;
  const NavierStokesProblem& problem() const;
  FlowState state() const;
  SolverHistory history() const;
  /// Puts a history() back. Throws std::invalid_argument on sizes that do not match this space.
  void restore_history(const SolverHistory& history);
  std::span<const double> solution() const;  ///< the global dof vector (TaylorHoodSpace numbering)

  /// Force and torque on the body bounded by `marker`, at the current state. The residual-based value uses the
  /// momentum residual of the last solve (including its time-derivative terms).
  SurfaceForces surface_forces(int marker, const Eigen::Vector2d& about) const;
  /// The same on the union of several markers' boundaries (e.g. all walls of a box): each boundary node counts
  /// once, so a corner node shared by two markers is not counted twice.
  SurfaceForces surface_forces(std::span<const int> markers, const Eigen::Vector2d& about) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::fluid
