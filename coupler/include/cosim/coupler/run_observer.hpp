// What the coupled time loop reports, step by step, to whoever records it (the HDF5 recorder, tests).
#pragma once

#include "cosim/coupler/fluid_energy_ledger.hpp"
#include "cosim/wire/messages.hpp"

#include <cstdint>
#include <vector>

namespace cosim::coupler {

/// The state after one DEM step (or the initial state, step 0).
struct StepState {
  std::uint64_t step = 0;  ///< DEM steps taken
  double time = 0.0;       ///< s
  const std::vector<wire::ParticleState>* states = nullptr;  ///< N, in Setup order
  const std::vector<wire::WallVelocity>* walls = nullptr;
  /// The latest fluid solution (N, pressure and viscous parts), null in a dry run.
  const std::vector<wire::FluidLoad>* fluid_loads = nullptr;
  bool last = false;  ///< the last state of the run (the end time is reached)
  /// The DEM's energy budget at `time` (null: the DEM keeps none), the fluid's cumulative terms (null: dry, or a
  /// fluid that sends no energy integrals).
  const wire::DemEnergy* dem_energy = nullptr;
  const FluidEnergyLedger* fluid_energy = nullptr;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// The DEM's Setup (full outlines), before the first step, once every solver has accepted its Setup (and, on
  /// a restart, restored its part of the checkpoint): an observer that writes a file creates it here, so a run a
  /// solver refuses leaves none.
  virtual void on_setup(const wire::Setup& dem_setup) = 0;
  /// Whether a frame will be written for the state at `step`, `time` (then the loop fetches fluid fields).
  virtual bool frame_due(std::uint64_t step, double time, bool last) const = 0;
  /// Called for the initial state and after every DEM step. `fluid_frame` is set when frame_due() said so and
  /// the fluid provides fields.
  virtual void on_state(const StepState& state, const wire::FluidFrame* fluid_frame) = 0;
};

}  // namespace cosim::coupler
