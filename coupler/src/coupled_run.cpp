#include "cosim/coupler/coupled_run.hpp"

#include "cosim/geometry/polygon.hpp"

#include <chrono>
#include <cmath>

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
  time_ = dem_setup_.start_time;
  observer_.on_setup(dem_setup_);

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
    solve_fluid();
  }
  report_state();
}

bool CoupledRun::finished() const { return time_ >= dem_setup_.end_time - 0.5 * dem_setup_.dt; }

void CoupledRun::solve_fluid() {
  const double dt_fluid = every_ * dem_setup_.dt;
  wire::StepRequest request;
  request.step = fluid_step_;
  request.time = time_ - dt_fluid;
  request.dt = dt_fluid;
  request.walls = walls_;
  request.states = states_;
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
  seconds_.mesh += reply.seconds.mesh;
  seconds_.messaging += std::max(0.0, round_trip - reply.seconds.compute - reply.seconds.mesh);
  remeshes_ += reply.remeshes;
  fluid_loads_ = std::move(reply.loads);
  FluidSample sample{time_, {}};
  sample.loads.reserve(fluid_loads_.size());
  for (const auto& l : fluid_loads_) sample.loads.push_back(l.total());
  schedule_.push(std::move(sample));
  ++fluid_step_;
}

void CoupledRun::advance() {
  if (fluid_ && step_ % static_cast<std::uint64_t>(every_) == 0 && step_ > 0) solve_fluid();
  wire::StepRequest request;
  request.step = step_;
  request.time = time_;
  request.dt = dem_setup_.dt;
  if (fluid_) request.loads = schedule_.loads_at(time_ + dem_setup_.dt);
  const auto t0 = Clock::now();
  auto reply = dem_.request<wire::StepReply>(request);
  const double round_trip = seconds_since(t0);
  check_dem_reply(reply, time_ + dem_setup_.dt);
  seconds_.dem += reply.seconds.compute;
  seconds_.messaging += std::max(0.0, round_trip - reply.seconds.compute);
  states_ = std::move(reply.states);
  walls_ = std::move(reply.walls);
  time_ = reply.time;
  ++step_;
  report_state();
}

void CoupledRun::check_dem_reply(const wire::StepReply& reply, double expected_time) const {
  const std::string where = " in step " + std::to_string(step_);
  if (reply.step != step_)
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
                       std::to_string(step_) + ", expected t = " + std::to_string(expected_time) + " s");
}

void CoupledRun::report_state() {
  StepState state{step_, time_, &states_, &walls_, fluid_ ? &fluid_loads_ : nullptr, finished()};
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
