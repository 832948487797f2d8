// The coupled time loop: a DEM and optionally a fluid, both only through cosim.proto.
//
// Staggering (docs/coupling.md has the message sequence): with the DEM at t_n = n·dt and a fluid solve due at
// n (the solve steps and the fluid step dt_f = (n − n_prev)·dt come from fluid_step_policy.hpp: k = coupling.every
// DEM steps per fluid step, coupling.every_in_pulse in pulse windows, ramped in between),
//   1. fluid: StepRequest{time = t_n − dt_f, dt = dt_f, states X^n, V^n, walls W(t_n)} -> loads F(t_n);
//   2. DEM:   StepRequest{time = t_n, dt, loads F̃(t_{n+1})} -> states X^{n+1}, V^{n+1}, walls W(t_{n+1}),
// where F̃ is held or extrapolated from the last two fluid solutions (fluid_load_schedule.hpp). The fluid is at
// rest at t_0 − dt_f: its first solve is an impulsive start to the initial particle velocities.
// Without a fluid (dry) only step 2 runs, with no loads: the DEM then computes exactly what `dem run` does.
// With sub-cycling (k > 1) step 2 is one request for the k DEM steps up to the next fluid solve (or the next
// output frame, if sooner): the DEM evaluates the held or extrapolated loads itself (StepRequest.load_slopes).
//
// coupling.scheme = implicit: a coupled step t_n -> t_{n+k} is iterated to its fixed point (interface_relaxation):
//   F_0 = F̃(t_{n+k}) (the explicit scheme's load), then for i = 0, 1, ...:
//   DEM:   k steps from its state at t_n with the loads interpolated linearly from F(t_n) to F_i   -> X_i, V_i
//   fluid: one step t_n -> t_{n+k} from its state at t_n to X_i, V_i                               -> H(F_i)
//   until |H(F_i) - F_i| <= tolerance·|H(F_i)|; every request after the first has `repeat` set, so each solver
//   restores its start-of-step state first.
#pragma once

#include "cosim/coupler/coupled_run_state.hpp"
#include "cosim/coupler/fluid_load_schedule.hpp"
#include "cosim/coupler/fluid_step_policy.hpp"
#include "cosim/coupler/interface_relaxation.hpp"
#include "cosim/coupler/run_observer.hpp"
#include "cosim/coupler/solver_link.hpp"
#include "cosim/scenario/scenario.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace cosim::coupler {

/// Wall time of a run by activity, s. dem/fluid are what the solvers report as their own work, mesh the fluid's
/// mesh motion and re-meshing, messaging the rest of each round trip (encode, transfer, decode).
struct RunSeconds {
  double total = 0.0;
  double dem = 0.0;
  double fluid = 0.0;
  double mesh = 0.0;
  double messaging = 0.0;
  double fluid_assemble = 0.0;  ///< parts of `fluid`, as the fluid solver reports them (0 when it does not split)
  double fluid_factor = 0.0;
  double fluid_solve = 0.0;
};

/// Sub-iterations of the implicit scheme (all zero for the explicit one).
struct IterationCounts {
  std::uint64_t steps = 0;       ///< implicit coupled steps taken
  std::uint64_t iterations = 0;  ///< fluid solves (= DEM requests) in them
  int max_per_step = 0;
  double last_omega = 0.0;       ///< the Aitken factor of the last update
};

class CoupledRun {
 public:
  /// @param fluid null for a dry run. Links and observer are not owned and must outlive the run.
  CoupledRun(const scenario::Scenario& scenario, SolverLink& dem, SolverLink* fluid, RunObserver& observer);

  /// Handshakes (checking kind and capabilities), the DEM's Setup, the fluid's Setup (cores) and the first
  /// fluid solve; reports the initial state.
  void start();
  /// A restart (coupled_checkpoint.cpp): the set-up of start() (handshakes and Setups, no fluid solve, no
  /// output), then each solver restores its part of `checkpoint` (CheckpointRequest, restore) and the coupler
  /// continues from `state`. Throws SolverFailed if a solver refuses or is at another time.
  void resume(const std::filesystem::path& checkpoint, const CoupledRunState& state);
  /// Asks each solver to add its part to the checkpoint file `checkpoint` (created by the caller, closed).
  /// Only between two advance() calls.
  void checkpoint_solvers(const std::filesystem::path& checkpoint);
  /// The coupler's own state between two advance() calls (coupled_checkpoint.cpp).
  CoupledRunState state() const;
  /// True once time() has reached the end time (within half a step).
  bool finished() const;
  /// One DEM step, preceded by a fluid solve when one is due. @pre start() was called.
  void advance();
  /// Reports the current state once more as the last of the run (a stop between two advance() calls), so the
  /// observer writes its frame if it has not. @pre start() or resume() was called.
  void report_last_state();
  /// Shuts both solvers down (never throws).
  void shut_down();

  std::uint64_t step() const { return step_; }
  double time() const { return time_; }
  double dt() const { return dem_setup_.dt; }
  std::uint64_t fluid_steps() const { return fluid_step_; }
  std::uint64_t remeshes() const { return remeshes_; }
  /// Work statistics of this process's fluid solves (like the timings, not part of a checkpoint).
  std::uint64_t fluid_factorizations() const { return fluid_factorizations_; }
  std::uint64_t fluid_krylov_iterations() const { return fluid_krylov_iterations_; }
  const RunSeconds& seconds() const { return seconds_; }
  const IterationCounts& iteration_counts() const { return counts_; }
  std::uint64_t dem_requests() const { return dem_requests_; }
  /// Threads each solver computes with, as its Handshake says (0: not reported, or no fluid).
  std::uint32_t dem_threads() const { return dem_.handshake().threads; }
  std::uint32_t fluid_threads() const { return fluid_ ? fluid_->handshake().threads : 0; }
  const std::vector<wire::ParticleState>& states() const { return states_; }
  const wire::Setup& dem_setup() const { return dem_setup_; }

 private:
  /// Fluid step to the current DEM state; `repeat`: redo the last one from its start state. Returns the loads.
  wire::StepReply fluid_step(bool repeat, double dt_fluid);
  /// Handshakes (checking kind and capabilities), the DEM's Setup and the fluid's Setup (cores).
  void set_up();
  /// Records a fluid solution at the current time as the latest one.
  void accept_fluid(wire::StepReply reply);
  /// The fluid step to the current DEM step from the last solve (the policy's first span for the first solve).
  void solve_fluid();
  /// The DEM step of the next fluid solve: a pure function of the load schedule's two solve times (so a restart
  /// needs nothing new) and the policy. @pre a fluid and one solve done.
  std::uint64_t next_solve_step() const;
  /// e = ‖F_b − F_a‖/‖F_b‖ of the load schedule's two solves (absent with one), for the error-controlled step.
  std::optional<double> load_change() const;
  /// The DEM step index of a solve time (t = n·dt; runs start at t = 0).
  std::uint64_t step_of(double time) const;
  /// One DEM request for `substeps` steps; the m-th has the load loads + (m − 1)·dt·slopes. Updates the state.
  void dem_steps(std::uint32_t substeps, std::vector<wire::Load> loads, std::vector<wire::Load> slopes, bool repeat);
  /// DEM steps until the next fluid solve or output frame, whichever is first (at least 1).
  std::uint32_t steps_in_request() const;
  void advance_implicit(std::uint32_t substeps);
  void report_state(bool last = false);
  void check_dem_reply(const wire::StepReply& reply, double expected_time, std::uint64_t expected_step) const;

  const scenario::Scenario& scenario_;
  SolverLink& dem_;
  SolverLink* fluid_;
  RunObserver& observer_;
  int every_;
  FluidLoadSchedule schedule_;
  std::optional<FluidStepPolicy> policy_;  ///< made in set_up (needs the DEM's dt)

  wire::Setup dem_setup_;
  std::vector<wire::ParticleState> states_;
  std::vector<wire::WallVelocity> walls_;
  std::vector<wire::FluidLoad> fluid_loads_;
  std::optional<wire::DemEnergy> dem_energy_;      ///< the DEM's budget as its last reply (or its Setup)
  std::optional<FluidEnergyLedger> fluid_energy_;  ///< accumulated over the accepted fluid solves
  std::uint64_t step_ = 0;
  double time_ = 0.0;
  std::uint64_t fluid_step_ = 0;
  std::uint64_t remeshes_ = 0;
  std::uint64_t fluid_factorizations_ = 0;
  std::uint64_t fluid_krylov_iterations_ = 0;
  RunSeconds seconds_;
  IterationCounts counts_;
  double omega_ = 0.5;  ///< Aitken factor the next implicit step starts from
  std::vector<double> load_scale_;  ///< per particle: the bounding radius, m (torque / radius in the residual)
  std::uint64_t dem_requests_ = 0;
  // The DEM's state before the step being iterated (restored on a repeat by the solvers; kept here to resend).
  std::vector<wire::ParticleState> start_states_;
  std::vector<wire::WallVelocity> start_walls_;
  double start_time_ = 0.0;
  std::uint64_t start_step_ = 0;
};

/// The particle cores: each body-frame outline scaled about its centroid by `core_ratio` (paper Fig. 3).
wire::Setup cores_of(const wire::Setup& dem_setup, double core_ratio);

}  // namespace cosim::coupler
