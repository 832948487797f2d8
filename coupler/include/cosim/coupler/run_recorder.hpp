// Writes a coupled run into one HDF5 run file through cosim::output (docs/output.md): the DEM contract
// (/series, /frames, /particles) from the DEM's states, plus the fluid: per-particle fluid forces every frame
// (/fluid/force, /fluid/force_pressure, /fluid/force_viscous, /fluid/torque) and, when the fluid provides
// fields, its mesh versions, velocity and pressure.
#pragma once

#include "cosim/coupler/run_observer.hpp"
#include "cosim/output/energy_columns.hpp"
#include "cosim/output/output_window.hpp"
#include "cosim/output/run_file.hpp"
#include "cosim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <optional>

namespace cosim::coupler {

/// When output is written — the rule of `dem run` (dem/src/recording.cpp, drive()), so that a dry run through
/// the coupler writes the same frames: the initial state, then the first state within half a step of or after
/// each output time (output times advance by output.interval, at least dt, from the start), every state inside
/// output.window (widened by half a step), and the last state of the run. Pure value type.
class OutputSchedule {
 public:
  OutputSchedule(const scenario::Output& output, double start_time, double dt)
      : interval_(output::interval_on_the_step_grid(output.interval, dt)),
        window_(output.window),
        half_step_(0.5 * dt),
        next_(start_time) {}
  bool due(double time) const;
  /// Records that the state at `time` was written.
  void written(double time);
  double next_output() const { return next_; }          ///< s (checkpoints)
  void set_next_output(double time) { next_ = time; }   ///< a restart continues the schedule's phase

 private:
  double interval_;
  std::optional<scenario::TimeWindow> window_;
  double half_step_;
  double next_;  // s, the next output time
};

class RunRecorder final : public RunObserver {
 public:
  /// `file` is not owned and must outlive the recorder.
  RunRecorder(output::RunFile& file, const scenario::Scenario& scenario, bool with_fluid, bool fluid_fields);

  void on_setup(const wire::Setup& dem_setup) override;
  bool frame_due(std::uint64_t step, double time, bool last) const override;
  void on_state(const StepState& state, const wire::FluidFrame* fluid_frame) override;

  std::optional<Eigen::Vector2d> last_com() const { return last_com_; }

  /// Where the output stands, for a coupled checkpoint: the schedule's next output time and the last step
  /// written. resume() puts it back (after on_setup), so a restart writes the frames the run would have.
  struct Phase {
    double next_output = 0.0;                 ///< s
    std::optional<std::uint64_t> last_written;
  };
  Phase phase() const { return {schedule_->next_output(), last_written_}; }
  void resume(const Phase& phase) {
    schedule_->set_next_output(phase.next_output);
    last_written_ = phase.last_written;
  }

 private:
  void write_fluid(const StepState& state, const wire::FluidFrame* fluid_frame);
  void write_energy(const StepState& state);

  output::RunFile& file_;
  Eigen::Vector2d gravity_;
  bool with_fluid_;
  bool fluid_fields_;
  std::optional<OutputSchedule> schedule_;  // from on_setup (needs dt)
  const scenario::Output& output_;
  std::optional<std::uint64_t> last_written_;
  std::vector<double> mass_, inertia_;
  std::optional<Eigen::Vector2d> last_com_;
  /// The energy budget's /series/energy (output/energy_columns.hpp), when the DEM's Setup carries its budget.
  std::optional<output::EnergyColumns> energy_;
  // Fluid forces when the fluid provides no fields (else RunFile::append_fluid_frame writes them).
  output::AppendableDataset* force_ = nullptr;
  output::AppendableDataset* force_pressure_ = nullptr;
  output::AppendableDataset* force_viscous_ = nullptr;
  output::AppendableDataset* torque_ = nullptr;
  output::AppendableDataset* torque_pressure_ = nullptr;
  output::AppendableDataset* torque_viscous_ = nullptr;
  std::vector<std::array<std::uint32_t, 3>> mesh_triangles_;  // of the last mesh version written
  std::int64_t mesh_version_ = -1;
};

}  // namespace cosim::coupler
