#pragma once
// A dem::SimulationState in an HDF5 group, and the `dem run` checkpoint (docs/reliability.md, "Checkpoint and
// restart", for the layout).

#include "cosim/dem/recording.hpp"
#include "cosim/dem/simulation_state.hpp"
#include "cosim/output/h5_file.hpp"
#include "cosim/scenario/scenario.hpp"

#include <filesystem>
#include <optional>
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

/// The state in `group` of the checkpoint at `path` (a coupled checkpoint's "/dem"), for a restore.
/// OutputError as read_dem_checkpoint. Both read the file in a child process first (output::read_in_child_first).
SimulationState read_checkpoint_state(const std::filesystem::path& path, std::string_view group);

/// The group of a `dem prepare` run file that holds the settled packing's full state (write_state layout): the
/// contact memory (tangential springs, overlap areas) and predictor–corrector history of its last frame.
inline constexpr std::string_view kPreparedStateGroup = "/dem/final_state";

/// For particles.from a `dem prepare` file whose chosen frame is its last one and which holds a final state:
/// that state. Empty for any other scenario or frame (a run from it starts with all springs at zero).
/// OutputError naming the file for a final state that is unreadable or does not belong to the last frame.
std::optional<SimulationState> prepared_state(const scenario::Scenario& scenario);

/// Reads particles.from (when the scenario has one) in a child process, as particles_from and prepared_state
/// will: returns when they would succeed, throws their error when they would fail, and output::ForeignFileCrash
/// naming the file when libhdf5 crashes on it (output/foreign_file_guard.hpp). Call it before particles_from.
void check_particle_source(const scenario::Scenario& scenario);

/// Replaces `particles` (read from the prepared file's last frame by particles_from, outlines re-centred and
/// masses recomputed: equal up to round-off) by the final state's own, to the bit, when they agree to 1e-12
/// relative (same shapes, same density); returns whether it did. Another density keeps `particles`.
bool adopt_prepared_particles(std::vector<Particle>& particles, const SimulationState& prepared);

/// Continues a prepared packing in `simulation` (built from the same file's particles): the packing's contact
/// memory, and — when its dt, outlines, masses and inertias are this simulation's to the bit — its
/// predictor–corrector history, so the run continues the settling run to the bit. The clock, step and contact
/// counters stay at zero: the run's own time starts at t = 0.
void continue_prepared(Simulation& simulation, const SimulationState& prepared);

}  // namespace cosim::dem
