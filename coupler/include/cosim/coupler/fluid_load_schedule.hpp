// Fluid loads between fluid solves (coupling.every = k > 1, and the one-step lag of the staggered scheme):
// the DEM step ending at time t applies F(t), approximated from the last two fluid solutions
// (t_a, F_a) and (t_b, F_b), t_a < t_b <= t:
//   hold:         F(t) = F_b                                        error O(t - t_b): first order in k·dt
//   extrapolate:  F(t) = F_b + (t - t_b) / (t_b - t_a) · (F_b - F_a) error O((k·dt)²): second order
// With only one solution yet, both hold. See docs/coupling.md for the staggering and measured errors.
#pragma once

#include "cosim/scenario/scenario.hpp"
#include "cosim/wire/messages.hpp"

#include <optional>
#include <vector>

namespace cosim::coupler {

/// A fluid solution: the total (pressure + viscous) load on every particle at `time`.
struct FluidSample {
  double time = 0.0;  ///< s
  std::vector<wire::Load> loads;
};

/// The last two fluid solutions (pure value type).
class FluidLoadSchedule {
 public:
  explicit FluidLoadSchedule(scenario::CouplingForces mode) : mode_(mode) {}

  /// Records a new solution; `sample.time` must be later than the last one.
  void push(FluidSample sample);
  bool empty() const { return !latest_; }
  /// F(t) as in the file comment. @pre !empty().
  std::vector<wire::Load> loads_at(double time) const;
  /// dF/dt of loads_at (zero when held or with one solution), N/m/s and N·m/m/s. @pre !empty().
  std::vector<wire::Load> slopes() const;
  /// The two solutions held (for checkpoints), and putting them back.
  const std::optional<FluidSample>& previous() const { return previous_; }
  const std::optional<FluidSample>& latest() const { return latest_; }
  void restore(std::optional<FluidSample> previous, std::optional<FluidSample> latest) {
    previous_ = std::move(previous);
    latest_ = std::move(latest);
  }

 private:
  scenario::CouplingForces mode_;
  std::optional<FluidSample> previous_;
  std::optional<FluidSample> latest_;
};

}  // namespace cosim::coupler
