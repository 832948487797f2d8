#include "cosim/coupler/coupled_run.hpp"

#include "cosim/geometry/polygon.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace cosim::coupler {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// `link`'s handshake must say it is a `kind` and have the capability `needed` (named for the message).
void require(const SolverLink& link, wire::SolverKind kind, bool capability, const char* capability_name) {
  const auto& h = link.handshake();
  if (h.kind != kind)
    throw SolverFailed("the " + link.name() + " solver '" + h.solver_name + "' is a " +
                       std::string(wire::to_string(h.kind)) + " solver, expected a " +
                       std::string(wire::to_string(kind)) + " solver");
  if (!capability)
    throw SolverFailed("the " + link.name() + " solver '" + h.solver_name + "' does not have the capability " +
                       capability_name);
}

}  // namespace

wire::Setup cores_of(const wire::Setup& dem_setup, double core_ratio) {
  wire::Setup out = dem_setup;
  for (auto& p : out.particles) p.outline = geometry::scaled_about_centroid(p.outline, core_ratio);
  out.outlines_are_cores = true;
  return out;
}

CoupledRun::CoupledRun(const scenario::Scenario& scenario, SolverLink& dem, SolverLink* fluid, RunObserver& observer)
    : scenario_(scenario),
      dem_(dem),
      fluid_(fluid),
      observer_(observer),
      every_(scenario.coupling.every),
      schedule_(scenario.coupling.forces) {}

void CoupledRun::start() {
  set_up();
  observer_.on_setup(dem_setup_);
  if (fluid_) solve_fluid();
  report_state();
}

void CoupledRun::set_up() {
  const wire::Hello hello{"", scenario_.resolved_yaml, scenario_.source_path.string()};

  auto dem_hello = hello;
  dem_hello.peer_name = dem_.name();
  dem_.set_handshake(dem_.request<wire::Handshake>(dem_hello));
  require(dem_, wire::SolverKind::dem, dem_.handshake().capabilities.provides_poses, "provides_poses");
  dem_setup_ = dem_.receive<wire::Setup>();
  if (dem_setup_.outlines_are_cores)
    throw SolverFailed("the dem solver sent particle cores in its Setup, expected full outlines");
  states_ = dem_setup_.initial;
  walls_ = dem_setup_.walls;
  dem_energy_ = dem_setup_.energy;
  time_ = dem_setup_.start_time;
  policy_.emplace(scenario_, dem_setup_.dt);
  load_scale_.clear();
  for (const auto& p : dem_setup_.particles) {
    double r = 0.0;
    for (const auto& v : p.outline) r = std::max(r, v.norm());
    load_scale_.push_back(r);
  }

  if (fluid_) {
    auto fluid_hello = hello;
    fluid_hello.peer_name = fluid_->name();
    fluid_->set_handshake(fluid_->request<wire::Handshake>(fluid_hello));
    const auto& caps = fluid_->handshake().capabilities;
    require(*fluid_, wire::SolverKind::fluid, caps.provides_forces, "provides_forces");
    if (every_ > 1 && !caps.supports_subcycling)
      throw SolverFailed("the fluid solver '" + fluid_->handshake().solver_name +
                         "' does not support sub-cycling (coupling.every = " + std::to_string(every_) + ")");
    const double core_ratio = scenario_.fluid ? scenario_.fluid->core_ratio : 1.0;
    const auto t0 = Clock::now();
    fluid_->request<wire::Ready>(cores_of(dem_setup_, core_ratio));
    seconds_.mesh += seconds_since(t0);
    // The fluid starts at rest: no kinetic energy, no dissipation, no power of gravity at the start time (a restart
    // replaces this ledger with its checkpoint's).
    fluid_energy_ = FluidEnergyLedger{};
    fluid_energy_->time = time_;
  }
}

bool CoupledRun::finished() const { return time_ >= dem_setup_.end_time - 0.5 * dem_setup_.dt; }

namespace {

/// The loads as one vector (fx, fy, torque / radius_i) per particle, N/m (interface_relaxation.hpp).
std::vector<double> packed(const std::vector<wire::Load>& loads, const std::vector<double>& radius) {
  std::vector<double> out;
  out.reserve(3 * loads.size());
  for (std::size_t i = 0; i < loads.size(); ++i) {
    out.push_back(loads[i].force.x());
    out.push_back(loads[i].force.y());
    out.push_back(loads[i].torque / radius[i]);
  }
  return out;
}

std::vector<wire::Load> unpacked(const std::vector<double>& x, const std::vector<double>& radius) {
  std::vector<wire::Load> out(radius.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {{x[3 * i], x[3 * i + 1]}, x[3 * i + 2] * radius[i]};
  return out;
}

std::vector<wire::Load> totals(const std::vector<wire::FluidLoad>& loads) {
  std::vector<wire::Load> out;
  out.reserve(loads.size());
  for (const auto& l : loads) out.push_back(l.total());
  return out;
}

}  // namespace

wire::StepReply CoupledRun::fluid_step(bool repeat, double dt_fluid) {
  wire::StepRequest request;
  request.step = fluid_step_;
  request.time = time_ - dt_fluid;
  request.dt = dt_fluid;
  request.walls = walls_;
  request.states = states_;
  request.repeat = repeat;
  const auto t0 = Clock::now();
  auto reply = fluid_->request<wire::StepReply>(request);
  const double round_trip = seconds_since(t0);
  if (reply.step != fluid_step_)
    throw SolverFailed("the fluid solver answered step " + std::to_string(reply.step) + ", expected step " +
                       std::to_string(fluid_step_));
  if (reply.loads.size() != states_.size())
    throw SolverFailed("the fluid solver sent loads for " + std::to_string(reply.loads.size()) + " particles in step " +
                       std::to_string(fluid_step_) + ", the DEM has " + std::to_string(states_.size()));
  seconds_.fluid += reply.seconds.compute;
  seconds_.fluid_assemble += reply.seconds.assemble;
  seconds_.fluid_factor += reply.seconds.factor;
  seconds_.fluid_solve += reply.seconds.solve;
  fluid_factorizations_ += reply.factorizations;        // every solve, repeats of an implicit step included
  fluid_krylov_iterations_ += reply.krylov_iterations;
  seconds_.mesh += reply.seconds.mesh;
  seconds_.messaging += std::max(0.0, round_trip - reply.seconds.compute - reply.seconds.mesh);
  return reply;
}

void CoupledRun::accept_fluid(wire::StepReply reply) {
  remeshes_ += reply.remeshes;  // of the accepted (last) iteration only: a repeat restores the mesh before it
  if (reply.fluid_energy) fluid_energy_ = after_fluid_solve(fluid_energy_, time_, *reply.fluid_energy);
  fluid_loads_ = std::move(reply.loads);
  schedule_.push({time_, totals(fluid_loads_)});
  ++fluid_step_;
}

void CoupledRun::dem_steps(std::uint32_t substeps, std::vector<wire::Load> loads, std::vector<wire::Load> slopes,
                           bool repeat) {
  wire::StepRequest request;
  request.step = step_;
  request.time = time_;
  request.dt = dem_setup_.dt;
  request.substeps = substeps;
  request.repeat = repeat;
  request.loads = std::move(loads);
  if (substeps > 1) request.load_slopes = std::move(slopes);
  const auto t0 = Clock::now();
  auto reply = dem_.request<wire::StepReply>(request);
  const double round_trip = seconds_since(t0);
  ++dem_requests_;
  check_dem_reply(reply, time_ + substeps * dem_setup_.dt, step_);
  seconds_.dem += reply.seconds.compute;
  seconds_.messaging += std::max(0.0, round_trip - reply.seconds.compute);
  states_ = std::move(reply.states);
  walls_ = std::move(reply.walls);
  dem_energy_ = reply.dem_energy;
  time_ = reply.time;
  step_ += substeps;
}

std::uint64_t CoupledRun::step_of(double time) const {
  return static_cast<std::uint64_t>(std::llround(time / dem_setup_.dt));
}

std::optional<double> CoupledRun::load_change() const {
  if (!schedule_.previous()) return std::nullopt;
  // e = ‖F_b − F_a‖/‖F_b‖ over (fx, fy, torque/radius) of every particle (the residual's units, N/m).
  const auto b = packed(schedule_.latest()->loads, load_scale_);
  const auto a = packed(schedule_.previous()->loads, load_scale_);
  double change = 0.0, size = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    change += (b[i] - a[i]) * (b[i] - a[i]);
    size += b[i] * b[i];
  }
  if (size == 0.0) return change == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return std::sqrt(change / size);
}

std::uint64_t CoupledRun::next_solve_step() const {
  const std::uint64_t latest = step_of(schedule_.latest()->time);
  const std::uint64_t span =
      schedule_.previous() ? latest - step_of(schedule_.previous()->time) : policy_->first_span();
  return latest + policy_->span_after(latest, span, load_change());
}

void CoupledRun::solve_fluid() {
  const std::uint64_t span = schedule_.empty() ? policy_->first_span() : step_ - step_of(schedule_.latest()->time);
  accept_fluid(fluid_step(false, static_cast<double>(span) * dem_setup_.dt));
}

std::uint32_t CoupledRun::steps_in_request() const {
  if (!fluid_) return 1;
  const double dt = dem_setup_.dt;
  // Steps left to the end time (the last one within half a step of it).
  const auto left = static_cast<std::uint64_t>(std::max(1.0, std::floor((dem_setup_.end_time - time_) / dt + 0.5)));
  const std::uint64_t next = next_solve_step();
  const std::uint64_t to_next = next > step_ ? next - step_ : 1;
  if (scenario_.coupling.scheme == scenario::CouplingScheme::implicit_iterated)
    return static_cast<std::uint32_t>(std::min(to_next, left));  // a coupled step is one fluid step: never cut
  const std::uint64_t to_solve = std::min(to_next, left);
  for (std::uint64_t m = 1; m < to_solve; ++m) {
    const double t = time_ + static_cast<double>(m) * dt;
    if (observer_.frame_due(step_ + m, t, t >= dem_setup_.end_time - 0.5 * dt)) return static_cast<std::uint32_t>(m);
  }
  return static_cast<std::uint32_t>(to_solve);
}

void CoupledRun::advance() {
  if (!fluid_) {
    dem_steps(1, {}, {}, false);
  } else if (scenario_.coupling.scheme == scenario::CouplingScheme::implicit_iterated) {
    advance_implicit(steps_in_request());
  } else {
    // >=: a restart with another policy may find the solve step behind it; it then solves at once.
    if (step_ > 0 && step_ >= next_solve_step()) solve_fluid();
    const auto substeps = steps_in_request();
    dem_steps(substeps, schedule_.loads_at(time_ + dem_setup_.dt), schedule_.slopes(), false);
  }
  report_state();
}

void CoupledRun::advance_implicit(std::uint32_t substeps) {
  start_states_ = states_;
  start_walls_ = walls_;
  start_time_ = time_;
  start_step_ = step_;
  const double dt = dem_setup_.dt, span = substeps * dt;
  const auto start_loads = totals(fluid_loads_);  // F(t_n)
  // Predictor F_0: the explicit scheme's load at the end of the step.
  std::vector<double> x = packed(schedule_.loads_at(time_ + span), load_scale_);
  AitkenRelaxation relaxation(omega_, scenario_.coupling.tolerance);
  for (int i = 0;; ++i) {
    if (i == scenario_.coupling.max_iterations)
      throw SolverFailed("implicit coupling: the coupled step " + std::to_string(start_step_) + " (t = " +
                         std::to_string(start_time_) + " s) did not converge in " + std::to_string(i) +
                         " sub-iterations: load residual " + std::to_string(relaxation.residual_ratio()) +
                         " of the loads, coupling.tolerance = " + std::to_string(scenario_.coupling.tolerance));
    const bool repeat = i > 0;
    if (repeat) {
      states_ = start_states_;
      walls_ = start_walls_;
      time_ = start_time_;
      step_ = start_step_;
    }
    // The m-th DEM step (m = 1..substeps) applies F(t_n) + m/substeps·(F_i − F(t_n)): linear in time.
    const auto end_loads = unpacked(x, load_scale_);
    std::vector<wire::Load> first(end_loads.size()), slopes(end_loads.size());
    for (std::size_t p = 0; p < end_loads.size(); ++p) {
      slopes[p].force = (end_loads[p].force - start_loads[p].force) / span;
      slopes[p].torque = (end_loads[p].torque - start_loads[p].torque) / span;
      first[p].force = start_loads[p].force + dt * slopes[p].force;
      first[p].torque = start_loads[p].torque + dt * slopes[p].torque;
    }
    dem_steps(substeps, std::move(first), std::move(slopes), repeat);
    auto reply = fluid_step(repeat, span);
    ++counts_.iterations;
    if (relaxation.update(x, packed(totals(reply.loads), load_scale_))) {
      accept_fluid(std::move(reply));
      break;
    }
  }
  ++counts_.steps;
  counts_.max_per_step = std::max(counts_.max_per_step, relaxation.iterations());
  counts_.last_omega = relaxation.omega();
  // The next step starts from this step's factor (the coupled problem changes slowly), kept in (0, 1].
  omega_ = std::clamp(relaxation.omega(), 0.05, 1.0);
}

void CoupledRun::check_dem_reply(const wire::StepReply& reply, double expected_time, std::uint64_t expected_step) const {
  const std::string where = " in step " + std::to_string(expected_step);
  if (reply.step != expected_step)
    throw SolverFailed("the dem solver answered step " + std::to_string(reply.step) + where);
  if (reply.states.size() != dem_setup_.particles.size())
    throw SolverFailed("the dem solver sent " + std::to_string(reply.states.size()) + " particle states" + where +
                       ", its Setup had " + std::to_string(dem_setup_.particles.size()));
  for (std::size_t i = 0; i < reply.states.size(); ++i)
    if (reply.states[i].id != dem_setup_.particles[i].id)
      throw SolverFailed("the dem solver sent particle id " + std::to_string(reply.states[i].id) + " at index " +
                         std::to_string(i) + where + ", its Setup had " + std::to_string(dem_setup_.particles[i].id));
  if (std::abs(reply.time - expected_time) > 1e-9 * std::max(1.0, std::abs(expected_time)))
    throw SolverFailed("the dem solver is at t = " + std::to_string(reply.time) + " s after step " +
                       std::to_string(expected_step) + ", expected t = " + std::to_string(expected_time) + " s");
}

void CoupledRun::report_last_state() { report_state(true); }

void CoupledRun::report_state(bool last) {
  StepState state{step_,
                  time_,
                  &states_,
                  &walls_,
                  fluid_ ? &fluid_loads_ : nullptr,
                  last || finished(),
                  dem_energy_ ? &*dem_energy_ : nullptr,
                  fluid_energy_ ? &*fluid_energy_ : nullptr};
  std::optional<wire::FluidFrame> frame;
  if (fluid_ && fluid_->handshake().capabilities.provides_fluid_fields && observer_.frame_due(step_, time_, state.last)) {
    const auto t0 = Clock::now();
    frame = fluid_->request<wire::FluidFrame>(wire::FrameRequest{fluid_step_ - 1});
    seconds_.messaging += seconds_since(t0);
  }
  observer_.on_state(state, frame ? &*frame : nullptr);
}

void CoupledRun::shut_down() {
  const auto grace = std::chrono::milliseconds(3000);
  dem_.shut_down(grace);
  if (fluid_) fluid_->shut_down(grace);
}

}  // namespace cosim::coupler
