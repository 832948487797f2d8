// The coupler's own state between two coupled steps: what CoupledRun::advance() reads besides the solvers'
// states (which each solver keeps and checkpoints itself). A plain value; part of a coupled checkpoint
// (coupled_checkpoint.hpp, docs/reliability.md "Coupled checkpoints").
#pragma once

#include "cosim/coupler/fluid_energy_ledger.hpp"
#include "cosim/coupler/fluid_load_schedule.hpp"
#include "cosim/wire/messages.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace cosim::coupler {

struct CoupledRunState {
  std::uint64_t step = 0;        ///< DEM steps taken (the next DEM StepRequest's step)
  double time = 0.0;             ///< s, the DEM's time
  std::uint64_t fluid_step = 0;  ///< fluid steps accepted (the next fluid StepRequest's step)
  std::uint64_t remeshes = 0;
  std::uint64_t dem_requests = 0;
  double omega = 0.5;            ///< Aitken factor the next implicit step starts from
  std::uint64_t implicit_steps = 0, implicit_iterations = 0;
  int implicit_max_per_step = 0;
  double implicit_last_omega = 0.0;
  std::vector<wire::ParticleState> states;  ///< the DEM's state at `time` (as its last reply)
  std::vector<wire::WallVelocity> walls;    ///< at `time`
  std::vector<wire::FluidLoad> fluid_loads; ///< of the last accepted fluid solve (empty when dry)
  std::optional<FluidSample> schedule_previous, schedule_latest;  ///< the load schedule's two solutions
  std::optional<wire::DemEnergy> dem_energy;          ///< the DEM's energy budget at `time`, as its last reply
  std::optional<FluidEnergyLedger> fluid_energy;      ///< the fluid's cumulative energy terms
};

}  // namespace cosim::coupler
