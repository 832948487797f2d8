#pragma once
// A dem::SimulationState in an HDF5 group, and the `dem run` checkpoint (docs/reliability.md, "Checkpoint and
// restart", for the layout).

#include "cosim/dem/recording.hpp"
#include "cosim/dem/simulation_state.hpp"
#include "cosim/output/h5_file.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace cosim::dem {

/// Writes `state` under `group` ("/dem"): attributes time, step_count, contacts_evaluated, dt, counts; datasets
/// of the bodies, poses, velocities, Nordsieck vectors, contact memory, external loads and last contacts.
void write_state(output::H5File& file, std::string_view group, const SimulationState& state);
/// Reads what write_state wrote. OutputError naming the file and the missing or mis-shaped item.
SimulationState read_state(const output::H5File& file, std::string_view group);

/// The checkpoint of a `dem run`: the simulation, where the output schedule stands, and the resolved scenario.
struct DemCheckpoint {
  SimulationState state;
  OutputPhase phase;
  std::string scenario_yaml;  ///< the run's resolved scenario
};

/// Writes atomically (output::write_checkpoint), program "dem run".
void write_dem_checkpoint(const std::filesystem::path& path, const DemCheckpoint& checkpoint);
/// OutputError for a file that is missing, truncated, foreign, of another version or program, or incomplete.
DemCheckpoint read_dem_checkpoint(const std::filesystem::path& path);

}  // namespace cosim::dem
