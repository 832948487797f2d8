// Plain value types for every message of common/proto/cosim.proto. The solvers and the coupler program
// against these; only common/wire/src sees Protobuf. Units and frames are those of cosim.proto (SI per 1 m
// depth, world frame = box frame, y up, angles counter-clockwise, torques about the centre of mass).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cosim::wire {

/// Version of cosim.proto's semantics. Both peers must agree exactly.
inline constexpr std::uint32_t kProtocolVersion = 1;

enum class SolverKind { dem, fluid };
enum class Wall { bottom, left, right, top };

/// Surface velocity of a wall (m/s); walls never move, the velocity carries the tapping (paper Sec. 6).
struct WallVelocity {
  Wall wall = Wall::bottom;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  friend bool operator==(const WallVelocity&, const WallVelocity&) = default;
};

/// Rigid-body state of one particle in the world frame.
struct ParticleState {
  std::uint32_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, centre of mass
  double angle = 0.0;                                   ///< rad, body frame to world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s
  double angular_velocity = 0.0;                        ///< rad/s
  friend bool operator==(const ParticleState&, const ParticleState&) = default;
};

/// Force (N/m, world frame) and torque about the centre of mass (N·m/m) on one particle.
struct Load {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double torque = 0.0;
  friend bool operator==(const Load&, const Load&) = default;
};
inline Load operator+(const Load& a, const Load& b) { return {a.force + b.force, a.torque + b.torque}; }

/// The fluid's action on one core: the boundary integrals' pressure part (paper eq. 6) and viscous part
/// (eqs. 7-8), and the variationally consistent (residual) load when the fluid provides it (cosim.proto).
struct FluidLoad {
  Load pressure;
  Load viscous;
  std::optional<Load> reaction;
  /// The load the particle is given: the reaction if present, else the boundary integral pressure + viscous.
  Load total() const { return reaction ? *reaction : pressure + viscous; }
  Load boundary_integral() const { return pressure + viscous; }
  friend bool operator==(const FluidLoad&, const FluidLoad&) = default;
};

struct Capabilities {
  bool provides_poses = false;
  bool provides_forces = false;
  bool supports_subcycling = false;
  bool provides_fluid_fields = false;
  friend bool operator==(const Capabilities&, const Capabilities&) = default;
};

struct Box {
  double width = 0.0;   ///< m
  double height = 0.0;  ///< m
  bool lid = false;
  friend bool operator==(const Box&, const Box&) = default;
};

/// One particle's shape: body-frame outline (CCW, centre of mass at the origin), mass and inertia.
struct ParticleShape {
  std::uint32_t id = 0;
  std::vector<Eigen::Vector2d> outline;  ///< m, body frame
  double mass = 0.0;                     ///< kg/m
  double inertia = 0.0;                  ///< kg·m²/m about the centre of mass
  friend bool operator==(const ParticleShape&, const ParticleShape&) = default;
};

// ---- messages -------------------------------------------------------------------------------------------

/// coupler -> solver, first message.
struct Hello {
  std::string peer_name;      ///< the coupler's name for this solver ("dem", "fluid")
  std::string scenario_yaml;  ///< the resolved scenario, after --set overrides
  std::string scenario_name;  ///< file it came from, for error messages
  friend bool operator==(const Hello&, const Hello&) = default;
};

/// solver -> coupler, reply to Hello.
struct Handshake {
  std::string solver_name;
  std::string solver_version;
  SolverKind kind = SolverKind::dem;
  Capabilities capabilities;
  std::uint32_t threads = 0;  ///< threads the solver computes with (0: not reported)
  friend bool operator==(const Handshake&, const Handshake&) = default;
};

/// DEM -> coupler: the energy budget at a time, J/m (cosim.proto DemEnergy).
struct DemEnergy {
  double kinetic_translational = 0.0, kinetic_rotational = 0.0, potential = 0.0, elastic = 0.0,
         tangential_spring = 0.0, normal_damping = 0.0, tangential_damping = 0.0, sliding = 0.0, wall_work = 0.0,
         external_work = 0.0, contact_model_work = 0.0, residual = 0.0;
  friend bool operator==(const DemEnergy&, const DemEnergy&) = default;
};

/// DEM -> coupler after the Handshake (full outlines); coupler -> fluid (cores). Sent once per run.
struct Setup {
  std::vector<ParticleShape> particles;
  bool outlines_are_cores = false;
  Box box;
  double dt = 0.0;          ///< s, DEM step
  double start_time = 0.0;  ///< s
  double end_time = 0.0;    ///< s
  std::vector<ParticleState> initial;  ///< same order and ids as `particles`
  std::vector<WallVelocity> walls;     ///< at start_time
  std::optional<DemEnergy> energy;     ///< DEM -> coupler: the energy budget at start_time
  friend bool operator==(const Setup&, const Setup&) = default;
};

/// fluid -> coupler, reply to Setup: the mesh is built.
struct Ready {
  std::uint64_t mesh_nodes = 0;
  std::uint64_t mesh_triangles = 0;
  friend bool operator==(const Ready&, const Ready&) = default;
};

/// coupler -> solver: advance from `time` to `time + dt` (see cosim.proto and docs/coupling.md).
struct StepRequest {
  std::uint64_t step = 0;
  double time = 0.0;
  double dt = 0.0;
  std::vector<WallVelocity> walls;
  std::vector<ParticleState> states;  ///< to the fluid: states at time + dt
  std::vector<Load> loads;            ///< to the DEM: fluid loads to apply (empty when dry)
  bool repeat = false;                ///< redo the last step from the state before it (implicit coupling)
  std::uint32_t substeps = 1;         ///< to the DEM: DEM steps of dt in this request (>= 1)
  std::vector<Load> load_slopes;      ///< to the DEM: d(loads)/dt within the request (empty: held), per s
  friend bool operator==(const StepRequest&, const StepRequest&) = default;
};

struct SolverSeconds {
  double compute = 0.0;   ///< s
  double mesh = 0.0;      ///< s
  double assemble = 0.0;  ///< s, fluid: part of compute (0 when not split)
  double factor = 0.0;    ///< s, fluid: part of compute
  double solve = 0.0;     ///< s, fluid: part of compute
  friend bool operator==(const SolverSeconds&, const SolverSeconds&) = default;
};

/// fluid -> coupler: the flow's energy integrals at the reply's time (cosim.proto FluidEnergy).
struct FluidEnergy {
  double kinetic = 0.0;           ///< J/m
  double dissipation_rate = 0.0;  ///< W/m, ∫ 2μ D:D
  double gravity_power = 0.0;     ///< W/m, ∫ ρ g·u
  friend bool operator==(const FluidEnergy&, const FluidEnergy&) = default;
};

/// solver -> coupler: the step is done, the solver is at `time`.
struct StepReply {
  std::uint64_t step = 0;
  double time = 0.0;
  std::vector<ParticleState> states;  ///< from the DEM
  std::vector<FluidLoad> loads;       ///< from the fluid
  std::vector<WallVelocity> walls;    ///< from the DEM, at `time`
  SolverSeconds seconds;
  std::uint32_t remeshes = 0;
  std::uint32_t factorizations = 0;     ///< fluid: numeric factorizations during this step
  std::uint32_t krylov_iterations = 0;  ///< fluid: Krylov iterations on a reused factorization
  std::optional<DemEnergy> dem_energy;      ///< from a DEM that keeps an energy budget
  std::optional<FluidEnergy> fluid_energy;  ///< from a fluid that computes its energy integrals
  friend bool operator==(const StepReply&, const StepReply&) = default;
};

struct FrameRequest {
  std::uint64_t step = 0;
  friend bool operator==(const FrameRequest&, const FrameRequest&) = default;
};

/// fluid -> coupler: mesh and fields at the vertices.
struct FluidFrame {
  std::uint64_t step = 0;
  double time = 0.0;
  std::vector<Eigen::Vector2d> nodes;                ///< m
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector2d> velocity;             ///< m/s, one per node
  std::vector<double> pressure;                      ///< N/m², one per node
  friend bool operator==(const FluidFrame&, const FluidFrame&) = default;
};

/// The sender cannot continue.
struct ErrorReport {
  std::string message;
  bool has_step = false;
  std::uint64_t step = 0;
  friend bool operator==(const ErrorReport&, const ErrorReport&) = default;
};

/// coupler -> solver: stop. solver -> coupler: acknowledged, exiting.
struct Shutdown {
  std::string reason;
  friend bool operator==(const Shutdown&, const Shutdown&) = default;
};

/// coupler -> solver, between steps: write this solver's part of a coupled checkpoint into `path` (restore =
/// false), or load it from there (restore = true; the next StepRequest is `next_step`). See cosim.proto.
struct CheckpointRequest {
  std::string path;
  bool restore = false;
  std::uint64_t next_step = 0;
  friend bool operator==(const CheckpointRequest&, const CheckpointRequest&) = default;
};

/// solver -> coupler: the state is written or restored; `time` is the solver's time in it, s.
struct CheckpointDone {
  std::string path;
  double time = 0.0;
  friend bool operator==(const CheckpointDone&, const CheckpointDone&) = default;
};

using Message = std::variant<Hello, Handshake, Setup, Ready, StepRequest, StepReply, FrameRequest, FluidFrame,
                             ErrorReport, Shutdown, CheckpointRequest, CheckpointDone>;

/// Name of the message type held, as in cosim.proto ("StepReply", ...), for error messages.
std::string_view message_name(const Message& message);

std::string_view to_string(SolverKind kind);
std::string_view to_string(Wall wall);

}  // namespace cosim::wire
