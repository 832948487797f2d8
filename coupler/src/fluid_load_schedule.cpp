#include "cosim/coupler/fluid_load_schedule.hpp"

#include <cassert>

namespace cosim::coupler {

void FluidLoadSchedule::push(FluidSample sample) {
  assert(!latest_ || sample.time > latest_->time);
  previous_ = std::move(latest_);
  latest_ = std::move(sample);
}

std::vector<wire::Load> FluidLoadSchedule::loads_at(double time) const {
  assert(latest_);
  if (mode_ == scenario::CouplingForces::hold || !previous_) return latest_->loads;
  // Linear extrapolation through (t_a, F_a), (t_b, F_b).
  const double s = (time - latest_->time) / (latest_->time - previous_->time);
  std::vector<wire::Load> out(latest_->loads.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& b = latest_->loads[i];
    const auto& a = previous_->loads[i];
    out[i].force = b.force + s * (b.force - a.force);
    out[i].torque = b.torque + s * (b.torque - a.torque);
  }
  return out;
}

std::vector<wire::Load> FluidLoadSchedule::slopes() const {
  assert(latest_);
  std::vector<wire::Load> out(latest_->loads.size());
  if (mode_ == scenario::CouplingForces::hold || !previous_) return out;
  const double span = latest_->time - previous_->time;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].force = (latest_->loads[i].force - previous_->loads[i].force) / span;
    out[i].torque = (latest_->loads[i].torque - previous_->loads[i].torque) / span;
  }
  return out;
}

}  // namespace cosim::coupler
