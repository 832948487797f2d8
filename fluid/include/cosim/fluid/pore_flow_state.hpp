// A complete, plain-value snapshot of a PoreFlow between two steps: everything the next step depends on.
// `PoreFlow::snapshot()` takes it, `PoreFlow::restore()` puts it back; the same `advance` calls after a restore
// repeat the original steps to the bit, across mesh motion and re-meshes (tests/checkpoint). Uses: implicit
// coupling sub-iterations, HDF5 checkpoints (fluid/src/checkpoint*.cpp).
//
// The mesh is stored as generated (CGAL's output: connectivity, boundary markers and the node positions at
// generation) together with the poses it was generated at: this is the mesh-motion reference (the hole nodes'
// body-frame coordinates, the re-mesh travel criterion, the ExtensionFrame::Reference extension). The current
// geometry is the P2 node positions (the mesh vertices first). Restoring rebuilds the Taylor–Hood space, the
// mesh motion and the solver from these, exactly as the original run built them (UMFPACK's symbolic analysis
// depends on the pattern only), unless the PoreFlow already holds the same mesh topology, which it then keeps.
//
// Not in it: the configuration (the restore target's own, PoreFlowConfig: the caller makes sure it is the run's),
// wall-clock timings, and MeshMotion's factorization counter (diagnostics).
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/fluid/mesh/mesh_motion.hpp"
#include "cosim/fluid/navier_stokes_solver.hpp"
#include "cosim/fluid/pore_flow.hpp"

namespace cosim::fluid {

/// The boundary data of the last step (PoreFlow::advance's arguments at t_n): a re-mesh at the start of the next
/// step projects u_n with them. Before the first step: all at rest.
struct PoreFlowBoundaryData {
  WallVelocities walls;
  std::vector<Eigen::Vector2d> core_velocities;  ///< of each core's pose position, m/s
  std::vector<double> core_angular_velocities;   ///< rad/s, CCW
};

struct PoreFlowState {
  Mesh generated_mesh;                         ///< the current mesh as CGAL generated it (positions at generation)
  std::vector<RigidPose> generated_poses;      ///< the cores' poses at generation
  std::vector<Eigen::Vector2d> p2_nodes;       ///< current P2 node positions (vertices first, then mid-edge), m
  std::vector<RigidPose> poses;                ///< the cores' poses at t_n
  PoreFlowBoundaryData boundary;               ///< of the step that ended at t_n
  SolverHistory solver;                        ///< u, p, the BDF history and the time t_n
  /// P2 node positions at t_{n−1} and t_n − t_{n−1}, for the BDF2 mesh velocity; empty after construction, a
  /// re-mesh or set_state (the next step is BDF1).
  std::vector<Eigen::Vector2d> p2_previous;
  double dt_previous = 0;
  int remesh_count = 0;                        ///< re-meshes since construction
  int mesh_version = 0;                        ///< 0 for the initial mesh, +1 per re-mesh
};

/// Bit-for-bit equality of every double (memcmp) and integer. For reproducibility tests.
bool bitwise_equal(const PoreFlowState& a, const PoreFlowState& b);
/// The same connectivity, boundary edges and markers, and node positions to the bit.
bool bitwise_equal(const Mesh& a, const Mesh& b);

}  // namespace cosim::fluid

namespace cosim::output {
class H5File;
}

namespace cosim::fluid {

/// Writes `state` under `group` (e.g. "/fluid") of a checkpoint file (layout: docs/reliability.md).
void write_state(output::H5File& file, std::string_view group, const PoreFlowState& state);
/// Reads what write_state wrote; output::OutputError naming the file and the missing or mis-shaped item.
PoreFlowState read_state(const output::H5File& file, std::string_view group);

}  // namespace cosim::fluid
